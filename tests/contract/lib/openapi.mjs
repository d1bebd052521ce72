// Loads api/openapi.yaml and validates HTTP exchanges against it: the operation is found by path and
// method, the response by status code, the schema by media type. An undocumented status or content type
// is a failure, and so is a body that does not match its schema.
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';
import YAML from 'yaml';

const here = path.dirname(fileURLToPath(import.meta.url));
export const SPEC_PATH = path.resolve(here, '../../../api/openapi.yaml');
export const SPEC_TEXT = readFileSync(SPEC_PATH, 'utf8');
export const SPEC = YAML.parse(SPEC_TEXT);

const COMPONENTS_ID = 'https://lemmm.invalid/openapi/components.json';
const METHODS = ['get', 'put', 'post', 'delete', 'options', 'head', 'patch', 'trace'];

/** Resolves a local JSON pointer reference ('#/a/b') in the spec. */
export function resolvePointer(ref, doc = SPEC) {
  if (!ref.startsWith('#')) throw new Error(`only local $refs are supported: ${ref}`);
  let node = doc;
  for (const raw of ref.slice(1).split('/').slice(1)) {
    const key = raw.replace(/~1/g, '/').replace(/~0/g, '~');
    if (node === null || typeof node !== 'object' || !(key in node)) throw new Error(`unresolvable $ref ${ref}`);
    node = node[key];
  }
  return node;
}

/** Follows $ref chains of non-schema objects (responses, examples, request bodies). */
export function deref(obj) {
  let seen = 0;
  while (obj && typeof obj === 'object' && typeof obj.$ref === 'string') {
    if (++seen > 20) throw new Error('$ref cycle');
    obj = resolvePointer(obj.$ref);
  }
  return obj;
}

// Schema $refs point into components/schemas; in Ajv they point into one schema resource holding them.
function rewriteRefs(node, prefix) {
  if (Array.isArray(node)) return node.map((n) => rewriteRefs(n, prefix));
  if (node === null || typeof node !== 'object') return node;
  const out = {};
  for (const [k, v] of Object.entries(node)) {
    if (k === '$ref' && typeof v === 'string') {
      if (!v.startsWith('#/components/schemas/')) throw new Error(`schema $ref outside components/schemas: ${v}`);
      out[k] = `${prefix}#/$defs/${v.slice('#/components/schemas/'.length)}`;
    } else {
      out[k] = rewriteRefs(v, prefix);
    }
  }
  return out;
}

export function makeAjv() {
  // strict: unknown keywords or ill-formed schemas are errors. OpenAPI's own schema keywords are allowed.
  const ajv = new Ajv2020({ strict: true, strictTypes: false, strictRequired: false, allErrors: true, verbose: false });
  addFormats(ajv);
  for (const kw of ['example', 'discriminator', 'xml', 'externalDocs']) ajv.addKeyword(kw);
  ajv.addSchema({ $id: COMPONENTS_ID, $defs: rewriteRefs(SPEC.components?.schemas ?? {}, '') });
  return ajv;
}

const ajv = makeAjv();
const compiled = new Map();

/** A compiled validator for a schema object of the spec (inline or $ref). */
export function validatorFor(schema, key) {
  if (!compiled.has(key)) compiled.set(key, ajv.compile(rewriteRefs(schema, COMPONENTS_ID)));
  return compiled.get(key);
}

/** A compiled validator for components/schemas/NAME. */
export function componentValidator(name) {
  if (!SPEC.components.schemas[name]) throw new Error(`no schema components/schemas/${name}`);
  return validatorFor({ $ref: `#/components/schemas/${name}` }, `component:${name}`);
}

export function formatErrors(errors, limit = 8) {
  const lines = (errors ?? []).slice(0, limit).map((e) => `  ${e.instancePath || '(root)'} ${e.message}${e.params && Object.keys(e.params).length ? ' ' + JSON.stringify(e.params) : ''} [${e.schemaPath}]`);
  if ((errors?.length ?? 0) > limit) lines.push(`  ... and ${errors.length - limit} more`);
  return lines.join('\n');
}

export function mediaTypeOf(contentType) {
  return (contentType ?? '').split(';')[0].trim().toLowerCase();
}

/** The operation object of METHOD PATH, or undefined. HEAD falls back to GET (the server answers HEAD on GET routes). */
export function operationFor(method, urlPath) {
  const p = SPEC.paths?.[urlPath.split('?')[0]];
  if (!p) return undefined;
  const m = method.toLowerCase();
  if (!METHODS.includes(m)) return undefined;
  return p[m] ?? (m === 'head' ? p.get : undefined);
}

/** The request body schema of METHOD PATH for application/json. */
export function requestSchemaValidator(method, urlPath) {
  const op = operationFor(method, urlPath);
  const rb = deref(op?.requestBody);
  const media = rb?.content?.['application/json'];
  if (!media?.schema) throw new Error(`${method} ${urlPath} documents no application/json request body`);
  return validatorFor(media.schema, `request:${method}:${urlPath}`);
}

/**
 * Checks one exchange against the contract; returns a list of problems (empty when it conforms) and the
 * parsed body. `res` = {status, contentType, text, headers (Headers)}.
 */
export function checkResponse(method, urlPath, res) {
  const problems = [];
  const op = operationFor(method, urlPath);
  let responses;
  let where;
  if (op) {
    responses = op.responses;
    where = `${method.toUpperCase()} ${urlPath}`;
  } else {
    // Unknown path or method: the contract says 404 with the NotFound problem; a POST without
    // Content-Length or with Transfer-Encoding is refused (411) before routing, on any path.
    responses = { 404: SPEC.components.responses.NotFound };
    if (method.toUpperCase() === 'POST') responses[411] = SPEC.components.responses.LengthRequired;
    where = `unmatched route ${method.toUpperCase()} ${urlPath} (components/responses/NotFound${method.toUpperCase() === 'POST' ? ', LengthRequired' : ''})`;
  }
  const code = String(res.status);
  const response = deref(responses[code] ?? responses[`${code[0]}XX`] ?? responses.default);
  if (!response) {
    problems.push(`${where}: status ${code} is not documented (documented: ${Object.keys(responses).join(', ')})`);
    return { problems, body: undefined };
  }
  // Documented headers present in the response must match their schemas.
  for (const [name, h0] of Object.entries(response.headers ?? {})) {
    const h = deref(h0);
    const value = res.headers?.get(name);
    if (value === null || value === undefined) {
      if (h.required) problems.push(`${where} ${code}: header ${name} is required`);
      continue;
    }
    if (h.schema) {
      const v = h.schema.type === 'integer' || h.schema.type === 'number' ? Number(value) : value;
      const validate = validatorFor(h.schema, `header:${where}:${code}:${name}`);
      if (!validate(v)) problems.push(`${where} ${code}: header ${name}=${value} does not match its schema\n${formatErrors(validate.errors)}`);
    }
  }
  const content = response.content ?? {};
  const media = mediaTypeOf(res.contentType);
  if (Object.keys(content).length === 0) {
    if (res.text.length > 0) problems.push(`${where} ${code}: a body was sent but none is documented`);
    return { problems, body: undefined };
  }
  const mt = content[media];
  if (!mt) {
    problems.push(`${where} ${code}: Content-Type "${res.contentType}" is not documented (documented: ${Object.keys(content).join(', ')})`);
    return { problems, body: undefined };
  }
  if (method.toUpperCase() === 'HEAD') return { problems, body: undefined };
  let body;
  if (media === 'application/json' || media.endsWith('+json')) {
    try {
      body = JSON.parse(res.text);
    } catch (e) {
      problems.push(`${where} ${code}: the body is not JSON (${e.message}): ${res.text.slice(0, 200)}`);
      return { problems, body: undefined };
    }
  } else {
    body = res.text;
  }
  if (mt.schema) {
    const validate = validatorFor(mt.schema, `response:${where}:${code}:${media}`);
    if (!validate(body)) problems.push(`${where} ${code} ${media}: the body does not match its schema\n${formatErrors(validate.errors)}`);
  }
  return { problems, body };
}

/** Every request example of every operation: [{method, path, name, value}]. */
export function requestExamples() {
  const out = [];
  for (const [p, item] of Object.entries(SPEC.paths)) {
    for (const m of METHODS) {
      const rb = deref(item[m]?.requestBody);
      for (const [media, mt] of Object.entries(rb?.content ?? {})) {
        if (mt.example !== undefined) out.push({ method: m.toUpperCase(), path: p, media, name: 'example', value: mt.example });
        for (const [name, ex] of Object.entries(mt.examples ?? {})) out.push({ method: m.toUpperCase(), path: p, media, name, value: deref(ex).value });
      }
    }
  }
  return out;
}

/** Every response example: [{method, path, status, media, name, example (the Example object or {value})}]. */
export function responseExamples() {
  const out = [];
  const visit = (method, p, responses) => {
    for (const [status, r0] of Object.entries(responses)) {
      const r = deref(r0);
      for (const [media, mt] of Object.entries(r.content ?? {})) {
        if (mt.example !== undefined) out.push({ method, path: p, status, media, name: 'example', example: { value: mt.example }, schema: mt.schema });
        for (const [name, ex] of Object.entries(mt.examples ?? {})) out.push({ method, path: p, status, media, name, example: deref(ex), schema: mt.schema });
      }
    }
  };
  for (const [p, item] of Object.entries(SPEC.paths)) for (const m of METHODS) if (item[m]) visit(m.toUpperCase(), p, item[m].responses);
  visit('ANY', '(components)', SPEC.components.responses ?? {});
  return out;
}

export function enumOf(name) {
  const e = SPEC.components.schemas[name]?.enum;
  if (!Array.isArray(e)) throw new Error(`components/schemas/${name} has no enum`);
  return e;
}
