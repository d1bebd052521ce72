// HTTP helpers for the contract tests. Every answer is checked against api/openapi.yaml (status, media
// type, body schema) before a test looks at it; a non-conforming answer throws.
import assert from 'node:assert/strict';
import net from 'node:net';
import http from 'node:http';

import { checkResponse } from './openapi.mjs';

export class ContractError extends assert.AssertionError {}

function conform(method, path, res) {
  const { problems, body } = checkResponse(method, path, res);
  if (problems.length) {
    throw new ContractError({
      message: `the answer to ${method} ${path} breaks the contract:\n${problems.join('\n')}\n(status ${res.status}, Content-Type ${res.contentType}, body ${res.text.slice(0, 300)}${res.text.length > 300 ? '...' : ''})`,
    });
  }
  return body;
}

export function makeClient(baseUrl) {
  /**
   * @param {string} method
   * @param {string} path
   * @param {{json?: unknown, body?: string|Uint8Array, contentType?: string|null, headers?: Record<string,string>}} [opts]
   *   json: serialised with Content-Type application/json (unless contentType says otherwise);
   *   body: sent as is (a string gets Content-Type application/json unless contentType is given;
   *   contentType null sends no Content-Type at all).
   */
  async function call(method, path, opts = {}) {
    const headers = { ...(opts.headers ?? {}) };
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
    const res = await fetch(baseUrl + path, { method, headers, body, signal: AbortSignal.timeout(60000) });
    const text = method.toUpperCase() === 'HEAD' ? '' : await res.text();
    const out = { status: res.status, contentType: res.headers.get('content-type'), headers: res.headers, text };
    out.body = conform(method, path, out);
    return out;
  }

  /** Sends raw bytes over a socket (for requests fetch cannot make) and parses the HTTP/1.1 answer. */
  async function raw(method, path, requestText) {
    const url = new URL(baseUrl);
    // Resolves as soon as a whole answer (headers and Content-Length bytes) is in, or at end of stream.
    const bytes = await new Promise((resolve, reject) => {
      let buf = Buffer.alloc(0);
      const sock = net.connect({ host: url.hostname, port: Number(url.port) }, () => sock.write(requestText));
      const complete = () => {
        const sep = buf.indexOf('\r\n\r\n');
        if (sep < 0) return false;
        const m = /\r\ncontent-length:\s*(\d+)/i.exec(buf.subarray(0, sep).toString('latin1'));
        return m !== null && buf.length >= sep + 4 + Number(m[1]);
      };
      sock.setTimeout(30000, () => sock.destroy(new Error('raw request timed out')));
      sock.on('data', (c) => {
        buf = Buffer.concat([buf, c]);
        if (complete()) {
          sock.destroy();
          resolve(buf);
        }
      });
      sock.on('end', () => resolve(buf));
      sock.on('error', reject);
    });
    const sep = bytes.indexOf('\r\n\r\n');
    assert.ok(sep > 0, `no HTTP answer: ${bytes.toString('latin1').slice(0, 200)}`);
    const head = bytes.subarray(0, sep).toString('latin1').split('\r\n');
    const status = Number(head[0].split(' ')[1]);
    const headers = new Headers();
    for (const line of head.slice(1)) {
      const i = line.indexOf(':');
      headers.append(line.slice(0, i).trim(), line.slice(i + 1).trim());
    }
    let bodyBuf = bytes.subarray(sep + 4);
    const len = headers.get('content-length');
    if (len !== null) bodyBuf = bodyBuf.subarray(0, Number(len));
    const out = { status, contentType: headers.get('content-type'), headers, text: bodyBuf.toString('utf8') };
    out.body = conform(method, path, out);
    return out;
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
      const req = http.request(
        {
          host: url.hostname,
          port: url.port,
          path: url.pathname,
          method: 'POST',
          agent: false,
          headers: { 'content-type': contentType, 'transfer-encoding': 'chunked', connection: 'keep-alive' },
        },
        (r) => {
          const parts = [];
          r.on('data', (c) => parts.push(c));
          r.on('end', () => {
            resolve({ status: r.statusCode, contentType: r.headers['content-type'], text: Buffer.concat(parts).toString('utf8'), headers: new Headers(Object.entries(r.headers).map(([k, v]) => [k, String(v)])) });
            req.destroy();
          });
          r.on('error', reject);
        },
      );
      req.on('error', reject);
      req.setTimeout(60000, () => req.destroy(new Error('chunked request timed out')));
      for (const c of chunks) req.write(c);
      req.end();
    });
    res.body = conform('POST', path, res);
    return res;
  }

  return {
    call,
    raw,
    chunked,
    get: (path, opts) => call('GET', path, opts),
    post: (path, json, opts = {}) => call('POST', path, { ...opts, json }),
  };
}
