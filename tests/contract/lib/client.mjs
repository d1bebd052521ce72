// HTTP helpers for the contract tests. Every answer is checked against api/openapi.yaml (status, media
// type, headers, body schema) before a test looks at it; a non-conforming answer throws.
import assert from 'node:assert/strict';
import net from 'node:net';
import http from 'node:http';
import zlib from 'node:zlib';

import { checkResponse } from './openapi.mjs';

export class ContractError extends assert.AssertionError {}

// opts.check false: the problems are returned in res.problems instead of thrown.
function conform(method, path, res, opts = {}) {
  const { problems, body } = checkResponse(method, path, res);
  if (opts.check === false) res.problems = problems;
  else if (problems.length) {
    throw new ContractError({
      message: `the answer to ${method} ${path.slice(0, 120)} breaks the contract:\n${problems.join('\n')}\n(status ${res.status}, Content-Type ${res.contentType}, body ${res.text.slice(0, 300)}${res.text.length > 300 ? '...' : ''})`,
    });
  }
  return body;
}

/** Decodes a chunked body; returns undefined while it is incomplete. */
function dechunk(buf) {
  const parts = [];
  let at = 0;
  for (;;) {
    const eol = buf.indexOf('\r\n', at);
    if (eol < 0) return undefined;
    const size = parseInt(buf.subarray(at, eol).toString('latin1').split(';')[0].trim(), 16);
    if (!Number.isFinite(size)) throw new Error(`bad chunk size line: ${buf.subarray(at, eol).toString('latin1').slice(0, 40)}`);
    if (size === 0) {
      const end = buf.indexOf('\r\n\r\n', eol);  // no trailers are sent: "0\r\n\r\n"
      return end < 0 ? undefined : Buffer.concat(parts);
    }
    if (buf.length < eol + 2 + size + 2) return undefined;
    parts.push(buf.subarray(eol + 2, eol + 2 + size));
    at = eol + 2 + size + 2;
  }
}

/** Splits the bytes of one HTTP/1.1 answer (after any 1xx) into {status, headers, body}; body undefined while incomplete. */
export function parseAnswer(buf, { head = false } = {}) {
  let start = 0;
  for (;;) {
    const sep = buf.indexOf('\r\n\r\n', start);
    if (sep < 0) return undefined;
    const lines = buf.subarray(start, sep).toString('latin1').split('\r\n');
    const status = Number(lines[0].split(' ')[1]);
    if (status >= 100 && status < 200) {
      start = sep + 4;  // 100 Continue: the answer follows
      continue;
    }
    const headers = new Headers();
    for (const line of lines.slice(1)) {
      const i = line.indexOf(':');
      if (i > 0) headers.append(line.slice(0, i).trim(), line.slice(i + 1).trim());
    }
    const rest = buf.subarray(sep + 4);
    let body;
    if (head || status === 204 || status === 304) body = Buffer.alloc(0);
    else if (/chunked/i.test(headers.get('transfer-encoding') ?? '')) body = dechunk(rest);
    else if (headers.get('content-length') !== null) {
      const n = Number(headers.get('content-length'));
      body = rest.length >= n ? rest.subarray(0, n) : undefined;
    }
    return { statusLine: lines[0], status, headers, body, rest };
  }
}

export function decodeBody(headers, bytes) {
  const enc = (headers.get('content-encoding') ?? '').toLowerCase();
  if (enc === 'gzip') return zlib.gunzipSync(bytes);
  if (enc === 'br') return zlib.brotliDecompressSync(bytes);
  return bytes;
}

/**
 * @param {string} baseUrl
 * @param {{headers?: Record<string,string>}} [defaults] headers sent with every request (e.g. Authorization)
 */
export function makeClient(baseUrl, defaults = {}) {
  const url0 = new URL(baseUrl);
  const defaultHeaders = defaults.headers ?? {};

  /**
   * @param {string} method
   * @param {string} path
   * @param {{json?: unknown, body?: string|Uint8Array, contentType?: string|null, headers?: Record<string,string>}} [opts]
   *   json: serialised with Content-Type application/json (unless contentType says otherwise);
   *   body: sent as is (a string gets Content-Type application/json unless contentType is given;
   *   contentType null sends no Content-Type at all).
   */
  async function call(method, path, opts = {}) {
    const headers = { ...defaultHeaders, ...(opts.headers ?? {}) };
    let body;
    if (opts.json !== undefined) body = JSON.stringify(opts.json);
    else if (opts.body !== undefined) body = opts.body;
    let contentType = opts.contentType === undefined ? (body !== undefined ? 'application/json' : undefined) : opts.contentType;
    if (contentType === null) {
      // fetch would add text/plain to a string body: send bytes, which carry no type.
      if (typeof body === 'string') body = new TextEncoder().encode(body);
    } else if (contentType !== undefined) {
      headers['content-type'] = contentType;
    }
    const res = await fetch(baseUrl + path, { method, headers, body, signal: AbortSignal.timeout(opts.timeoutMs ?? 60000) });
    const text = method.toUpperCase() === 'HEAD' ? '' : await res.text();
    const out = { status: res.status, contentType: res.headers.get('content-type'), headers: res.headers, text };
    out.body = conform(method, path, out, opts);
    return out;
  }

  /**
   * Sends raw bytes over a socket of its own (for requests fetch cannot make) and parses the HTTP/1.1
   * answer (Content-Length or chunked framing, gzip/br decoded, a 100 Continue skipped). Resolves once the
   * answer is complete, or at the end of the stream; a reset or broken pipe after the answer began (the
   * server refused a body it did not read) is not an error. With `waitClose` ms, waits that long after the
   * answer for the server to close the connection and reports it in `closed`.
   * @returns {Promise<{status, statusLine, contentType, headers, text, body, bytes, closed, elapsedMs}>}
   */
  async function raw(method, path, request, opts = {}) {
    const { timeoutMs = 30000, waitClose = 0, head = method.toUpperCase() === 'HEAD' } = opts;
    const t0 = Date.now();
    const got = await new Promise((resolve, reject) => {
      let buf = Buffer.alloc(0);
      let answer;
      let closed = false;
      let finished = false;
      let closeTimer;
      const sock = net.connect({ host: url0.hostname, port: Number(url0.port) });
      const finish = (why) => {
        if (finished) return;
        finished = true;
        clearTimeout(closeTimer);
        sock.destroy();
        if (!answer) answer = parseAnswer(buf, { head });
        if (!answer) reject(new Error(`no HTTP answer (${why}) after ${Date.now() - t0} ms: ${JSON.stringify(buf.toString('latin1').slice(0, 200))}`));
        else resolve({ answer, closed, elapsedMs: Date.now() - t0, bytes: buf });
      };
      sock.on('connect', async () => {
        const chunks = (Array.isArray(request) ? request : [request]).map((c) => (typeof c === 'string' ? Buffer.from(c, 'latin1') : Buffer.from(c)));
        const total = chunks.reduce((n, c) => n + c.length, 0);
        if (total <= (1 << 20)) {
          for (const c of chunks) sock.write(c, () => {});
          return;
        }
        // A large request: the server may refuse it from its headers (413) and close without reading
        // the rest. Wait a moment for such an answer, then write piece by piece, and stop writing once an
        // answer has begun (writing on could reset the connection before the answer is read).
        const write = (c) => new Promise((r) => sock.write(c, r));
        await write(chunks[0]);
        await new Promise((r) => { const t = setTimeout(r, 300); sock.once('data', () => { clearTimeout(t); r(); }); });
        for (const c of chunks.slice(1)) {
          for (let at = 0; at < c.length; at += 65536) {
            if (buf.length > 0 || sock.destroyed) return;
            await write(c.subarray(at, at + 65536));
          }
        }
      });
      sock.setTimeout(timeoutMs, () => finish('timed out'));
      sock.on('data', (c) => {
        buf = Buffer.concat([buf, c]);
        if (answer) return;
        const a = parseAnswer(buf, { head });
        if (a?.body !== undefined) {
          answer = a;
          answer.elapsedMs = Date.now() - t0;
          if (waitClose > 0) closeTimer = setTimeout(() => finish('close wait over'), waitClose);
          else finish('complete');
        }
      });
      sock.on('end', () => {
        closed = true;
        finish('end of stream');
      });
      sock.on('close', () => {
        closed = true;
        finish('closed');
      });
      sock.on('error', (e) => {
        if (buf.length > 0 || answer) finish(e.code);
        else if (!finished) {
          finished = true;
          reject(e);
        }
      });
    });
    const a = got.answer;
    let bodyBytes = a.body ?? a.rest;  // incomplete at end of stream: what came
    bodyBytes = decodeBody(a.headers, bodyBytes);
    const out = {
      status: a.status,
      statusLine: a.statusLine,
      contentType: a.headers.get('content-type'),
      headers: a.headers,
      text: bodyBytes.toString('utf8'),
      bytes: got.bytes,
      closed: got.closed,
      complete: a.body !== undefined,
      elapsedMs: a.elapsedMs ?? got.elapsedMs,
    };
    out.body = conform(method, path, out, opts);
    return out;
  }

  /**
   * Sends METHOD PATH over a socket of its own, as HTTP/1.1 with `Host`, `Connection: close` and (unless
   * `headers` has Content-Length or Transfer-Encoding, or `contentLength` is null) the body's
   * Content-Length. `body`: string, bytes, or an array of them (written one after the other).
   */
  async function send(method, path, { headers = {}, body, contentLength, ...opts } = {}) {
    const parts = body === undefined ? [] : (Array.isArray(body) ? body : [body]).map((b) => (typeof b === 'string' ? Buffer.from(b, 'utf8') : Buffer.from(b)));
    const size = parts.reduce((n, b) => n + b.length, 0);
    const all = { host: `${url0.hostname}:${url0.port}`, connection: 'close', ...Object.fromEntries(Object.entries(defaultHeaders).map(([k, v]) => [k.toLowerCase(), v])) };
    for (const [k, v] of Object.entries(headers)) all[k.toLowerCase()] = v;
    if (contentLength !== null && all['content-length'] === undefined && all['transfer-encoding'] === undefined && (body !== undefined || contentLength !== undefined)) {
      all['content-length'] = String(contentLength ?? size);
    }
    const head = `${method} ${path} HTTP/1.1\r\n${Object.entries(all).filter(([, v]) => v !== null).map(([k, v]) => `${k}: ${v}\r\n`).join('')}\r\n`;
    return raw(method, path, [Buffer.from(head, 'latin1'), ...parts], opts);
  }

  /**
   * POSTs `chunks` with Transfer-Encoding: chunked (no Content-Length), on a connection of its own that is
   * dropped after the first answer: the server answers 411 without reading the body, and whatever it makes
   * of the unread rest must not reach another request through a pooled keep-alive socket. (Connection:
   * keep-alive, so that the server does not close the connection under a body still being sent, which
   * could reset it before the answer is read.)
   */
  async function chunked(path, chunks, contentType = 'application/json') {
    const url = new URL(baseUrl + path);
    const res = await new Promise((resolve, reject) => {
      let answered = false;
      const req = http.request(
        {
          host: url.hostname,
          port: url.port,
          path: url.pathname,
          method: 'POST',
          agent: false,
          headers: { ...defaultHeaders, 'content-type': contentType, 'transfer-encoding': 'chunked', connection: 'keep-alive' },
        },
        (r) => {
          answered = true;
          const parts = [];
          r.on('data', (c) => parts.push(c));
          r.on('end', () => {
            resolve({ status: r.statusCode, contentType: r.headers['content-type'], text: Buffer.concat(parts).toString('utf8'), headers: new Headers(Object.entries(r.headers).map(([k, v]) => [k, String(v)])) });
            req.destroy();
          });
          r.on('error', reject);
        },
      );
      // The server may answer (413) and close while chunks are still being written: only an error before
      // any answer is one.
      req.on('error', (e) => { if (!answered) reject(e); });
      req.setTimeout(60000, () => req.destroy(new Error('chunked request timed out')));
      for (const c of chunks) req.write(c);
      req.end();
    });
    res.body = conform('POST', path, res);
    return res;
  }

  return {
    baseUrl,
    call,
    raw,
    send,
    chunked,
    get: (path, opts) => call('GET', path, opts),
    post: (path, json, opts = {}) => call('POST', path, { ...opts, json }),
  };
}
