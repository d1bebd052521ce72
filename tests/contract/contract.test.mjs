// Live contract tests of lemmm-server against api/openapi.yaml. Every answer is validated against the
// contract by lib/client.mjs (status documented for the operation, media type documented for the status,
// body valid against the schema); the tests below then check what a schema cannot say.
import assert from 'node:assert/strict';
import net from 'node:net';
import { isDeepStrictEqual } from 'node:util';
import { describe, test } from 'node:test';

import YAML from 'yaml';

import { useServerForTests, TRIAL, TRIAL_TEXT } from './lib/context.mjs';
import {
  SPEC,
  SPEC_TEXT,
  allResponses,
  componentValidator,
  deref,
  enumOf,
  formatErrors,
  requestExamples,
  requestSchemaValidator,
  responseExamples,
  validatorFor,
} from './lib/openapi.mjs';

let server;
let api;
let model; // GET /model

useServerForTests(async (s, a) => {
  server = s;
  api = a;
  model = (await api.get('/model')).body;
});

const COORDS = enumOf('CoordinateId');
const TORQUE_COORDS = enumOf('TorqueCoordinateId');
const MUSCLES = enumOf('MuscleId');
const QUANTITIES = enumOf('Quantity');
const ENDPOINT_QUANTITIES = {
  '/geometry': enumOf('GeometryQuantity'),
  '/muscle-state': enumOf('MuscleStateQuantity'),
  '/forces': QUANTITIES,
};
// What the server returns when `outputs` is absent (the /forces default is documented in the spec's
// description of POST /forces).
const DEFAULT_OUTPUTS = {
  '/geometry': ENDPOINT_QUANTITIES['/geometry'],
  '/muscle-state': ENDPOINT_QUANTITIES['/muscle-state'],
  '/forces': ['dynamic_force', 'force', 'activation'],
};
const N_FRAMES = TRIAL.time.length;

// ------------------------------------------------------------------------------------------ helpers

/** Pointers (RFC 6901) of every null or non-finite number in a JSON value. */
function nonFinite(value, ptr = '', out = []) {
  if (value === null) out.push(ptr);
  else if (typeof value === 'number') {
    if (!Number.isFinite(value)) out.push(ptr);
  } else if (Array.isArray(value)) value.forEach((v, i) => nonFinite(v, `${ptr}/${i}`, out));
  else if (typeof value === 'object') for (const [k, v] of Object.entries(value)) nonFinite(v, `${ptr}/${k.replace(/~/g, '~0').replace(/\//g, '~1')}`, out);
  return out;
}

/** [pointer, length] of every array of scalars below `value`. */
function leafSeries(value, ptr, out = []) {
  if (Array.isArray(value)) out.push([ptr, value.length]);
  else if (value && typeof value === 'object') for (const [k, v] of Object.entries(value)) leafSeries(v, `${ptr}/${k}`, out);
  return out;
}

function pointers(res) {
  return res.body.errors.map((e) => e.pointer);
}

/** Deep equality with numbers compared to 1e-9 relative (1e-12 absolute near zero). */
function assertApproxEqual(actual, expected, what, ptr = '') {
  if (typeof expected === 'number' && typeof actual === 'number') {
    assert.ok(Math.abs(actual - expected) <= 1e-12 + 1e-9 * Math.abs(expected), `${what}: ${ptr} is ${actual}, expected ${expected}`);
  } else if (Array.isArray(expected)) {
    assert.ok(Array.isArray(actual) && actual.length === expected.length, `${what}: ${ptr} has ${actual?.length} elements, expected ${expected.length}`);
    expected.forEach((e, i) => assertApproxEqual(actual[i], e, what, `${ptr}/${i}`));
  } else if (expected !== null && typeof expected === 'object') {
    assert.ok(actual !== null && typeof actual === 'object' && !Array.isArray(actual), `${what}: ${ptr} is not an object`);
    assert.deepEqual(Object.keys(actual), Object.keys(expected), `${what}: keys of ${ptr || '(root)'}`);
    for (const k of Object.keys(expected)) assertApproxEqual(actual[k], expected[k], what, `${ptr}/${k}`);
  } else {
    assert.equal(actual, expected, `${what}: ${ptr}`);
  }
}

function assertRequestValid(path, body) {
  const validate = requestSchemaValidator('POST', path);
  assert.ok(validate(body), `the contract rejects a request the server accepts (POST ${path}):\n${formatErrors(validate.errors)}`);
}

function assertRequestInvalid(path, body) {
  const validate = requestSchemaValidator('POST', path);
  assert.ok(!validate(body), `the contract's request schema of POST ${path} accepts a body the server rejects: ${JSON.stringify(body).slice(0, 200)}`);
}

const post = (path, body, opts) => api.post(path, body, opts);

/** The checks every 200 of a compute endpoint must pass beyond its schema. */
function checkComputeResponse(path, request, res, { frames, outputs }) {
  const b = res.body;
  assert.equal(b.endpoint, path);
  assert.equal(b.time.length, frames);
  assert.deepEqual(b.time, request.time, 'time is echoed');
  // 43 muscles, in the thesis' order, as GET /model lists them.
  assert.deepEqual(Object.keys(b.muscles), model.muscles.map((m) => m.id));
  // Exactly the selected quantities, in canonical order, and a unit for each.
  const canonical = QUANTITIES.filter((q) => outputs.includes(q));
  for (const [id, m] of Object.entries(b.muscles)) assert.deepEqual(Object.keys(m), canonical, `quantities of ${id}`);
  const unitKeys = Object.keys(b.units).filter((k) => !['time', 'coordinates', 'speeds'].includes(k) && !k.startsWith('frames.'));
  assert.deepEqual(unitKeys, canonical, 'units lists the quantities returned');
  // Moment arms exactly on the coordinates each muscle crosses; moment vectors for the joints crossed.
  for (const mm of model.muscles) {
    const m = b.muscles[mm.id];
    if (m.moment_arms) assert.deepEqual(Object.keys(m.moment_arms), mm.coordinates, `moment_arms keys of ${mm.id}`);
    if (m.moment_vectors) {
      const expect = [];
      if (mm.coordinates.some((c) => c.startsWith('hip_'))) expect.push('hip_x', 'hip_y', 'hip_z');
      if (mm.coordinates.includes('knee_angle')) expect.push('knee_z');
      if (mm.coordinates.includes('ankle_angle') || mm.coordinates.includes('subtalar_angle')) expect.push('ankle_z', 'subtalar_x');
      assert.deepEqual(Object.keys(m.moment_vectors), expect, `moment_vectors keys of ${mm.id}`);
    }
  }
  // Every series has one value per frame.
  const series = [
    ...leafSeries(b.coordinates, '/coordinates'),
    ...leafSeries(b.speeds, '/speeds'),
    ...leafSeries(b.muscles, '/muscles'),
    ...leafSeries(b.frames, '/frames'),
  ];
  const wrong = series.filter(([, n]) => n !== frames);
  assert.deepEqual(wrong, [], `series without ${frames} values`);
  // Nothing null or non-finite anywhere.
  assert.deepEqual(nonFinite(b), [], 'null or non-finite values in the response');
  // Warnings name frames that exist.
  for (const w of b.warnings) for (const f of w.frames ?? []) assert.ok(f < frames, `warning ${w.code} names frame ${f}`);
}

// A short valid trial in the joint convention (speeds given, so nothing is derived).
function shortTrial(extra = {}) {
  return {
    time: [0, 0.01, 0.02],
    coordinates: { hip_flexion: [0.1, 0.12, 0.14], knee_angle: [-0.5, -0.55, -0.6], ankle_angle: [0.05, 0.04, 0.03] },
    speeds: { hip_flexion: [2, 2, 2], knee_angle: [-5, -5, -5], ankle_angle: [-1, -1, -1] },
    ...extra,
  };
}
const ONE_FRAME_TORQUE = { time: [0], torques: { knee_angle: [5] } };

// ------------------------------------------------------------------------------------------ the contract itself

describe('the contract document', () => {
  test('every request example is valid for its operation and answered 200', async () => {
    const examples = requestExamples();
    assert.ok(examples.length >= 3, 'an example for each POST request');
    for (const path of ['/geometry', '/muscle-state', '/forces']) assert.ok(examples.some((e) => e.path === path), `an example for POST ${path}`);
    for (const ex of examples) {
      assertRequestValid(ex.path, ex.value);
      const res = await post(ex.path, ex.value);
      assert.equal(res.status, 200, `example ${ex.name} of ${ex.path}: ${res.text.slice(0, 300)}`);
      checkComputeResponse(ex.path, ex.value, res, { frames: ex.value.time.length, outputs: ex.value.outputs ?? DEFAULT_OUTPUTS[ex.path] });
    }
  });

  test('every response example matches its schema, and those with an x-request are what the server answers', async () => {
    const examples = responseExamples();
    // Examples with an x-request are sent (x-request.body as JSON, x-request.text as is; method POST
    // unless said otherwise) and compared: problem documents exactly, 200 bodies number by number.
    for (const status of ['200', '400', '404', '405', '415', '422']) assert.ok(examples.some((e) => e.status === status && e.example['x-request']), `a ${status} example with an x-request`);
    for (const path of ['/geometry', '/muscle-state', '/forces', '/healthz', '/model', '/metrics', '/openapi.yaml']) {
      assert.ok(examples.some((e) => e.path === path && e.status === '200'), `a 200 example for GET or POST ${path}`);
    }
    let sent = 0;
    const seen = new Set(); // a component's example is listed once per operation using it: send it once
    for (const ex of examples) {
      const validate = validatorFor(ex.schema, `example-schema:${ex.method}:${ex.path}:${ex.status}:${ex.media}`);
      assert.ok(validate(ex.example.value), `example ${ex.name} (${ex.path} ${ex.status}) does not match its schema:\n${formatErrors(validate.errors)}`);
      const req = ex.example['x-request'];
      if (!req || seen.has(ex.example)) continue;
      seen.add(ex.example);
      ++sent;
      const method = req.method ?? 'POST';
      const opts = {};
      if (req.text !== undefined) opts.body = req.text;
      else if (req.body !== undefined) opts.json = req.body;
      if (req.contentType !== undefined) opts.contentType = req.contentType;
      const res = await api.call(method, req.path, opts);
      const expectStatus = Number(ex.status);
      assert.equal(res.status, expectStatus, `example ${ex.name}: ${res.text.slice(0, 200)}`);
      if (res.status >= 400) {
        // instance is the request's id (the contract's check of every answer compares it with X-Request-Id).
        assert.equal(res.body.instance, res.headers.get('x-request-id'));
        assert.deepEqual({ ...res.body, instance: ex.example.value.instance }, ex.example.value, `the server's answer differs from example ${ex.name}`);
      } else if (res.body.meta) {
        // meta: the build's version and commit vary; the rest is the example's.
        const { meta, ...rest } = res.body;
        const { meta: exMeta, ...exRest } = ex.example.value;
        assert.equal(meta.server_version, res.headers.get('x-lemmm-version'));
        assert.deepEqual({ ...meta, server_version: exMeta.server_version, git_commit: exMeta.git_commit }, exMeta, `meta of example ${ex.name}`);
        assertApproxEqual(rest, exRest, `example ${ex.name}`);
      } else {
        assertApproxEqual(res.body, ex.example.value, `example ${ex.name}`);
      }
    }
    assert.ok(sent >= 10, `only ${sent} examples have an x-request`);
  });

  test('every response documents X-Request-Id and X-Lemmm-Version; 401 WWW-Authenticate, 405 Allow, 503 Retry-After, 408 Connection', () => {
    const all = allResponses();
    assert.ok(all.length > 30);
    for (const { where, status, response } of all) {
      assert.ok(status, `${where}: a component response of unknown status (lib/openapi.mjs allResponses)`);
      const headers = Object.fromEntries(Object.entries(response.headers ?? {}).map(([k, v]) => [k.toLowerCase(), deref(v)]));
      assert.equal(headers['x-request-id']?.required, true, `${where}: X-Request-Id (required)`);
      assert.equal(headers['x-lemmm-version']?.required, true, `${where}: X-Lemmm-Version (required)`);
      const must = { 401: 'www-authenticate', 405: 'allow', 503: 'retry-after', 408: 'connection' }[status];
      const probe = /\/(healthz|readyz) /.test(where);  // a probe's 503 is not a refusal to retry
      if (must && !(status === '503' && probe)) assert.equal(headers[must]?.required, true, `${where}: ${must} (required)`);
    }
  });

  test('security: bearerAuth is optional, every operation but the probes (/livez, /readyz, /healthz) and the web app may answer 401', () => {
    assert.equal(SPEC.components.securitySchemes.bearerAuth.type, 'http');
    assert.equal(SPEC.components.securitySchemes.bearerAuth.scheme, 'bearer');
    assert.deepEqual(SPEC.security, [{ bearerAuth: [] }, {}], 'a token is optional: only servers started with one require it');
    for (const [p, item] of Object.entries(SPEC.paths)) {
      for (const [m, op] of Object.entries(item).filter(([k]) => ['get', 'post', 'put', 'patch', 'delete', 'options', 'head'].includes(k))) {
        if (['/healthz', '/livez', '/readyz'].includes(p) || op.tags?.includes('web')) {
          assert.deepEqual(op.security, [], `${m.toUpperCase()} ${p} never needs a token`);
          assert.equal(op.responses['401'], undefined);
        } else {
          assert.ok(op.responses['401'], `${m.toUpperCase()} ${p} documents 401`);
        }
      }
    }
  });

  test('the identifier lists of the contract are those of GET /model', () => {
    assert.deepEqual(model.coordinates.map((c) => c.id), COORDS);
    assert.deepEqual(model.torque_coordinates, TORQUE_COORDS);
    assert.deepEqual(model.muscles.map((m) => m.id), MUSCLES);
    // The API description numbers the muscles too.
    for (const m of model.muscles) assert.match(SPEC.info.description, new RegExp(`\\b${m.number} \`${m.id}\``), `info.description numbers ${m.id}`);
  });
});

// ------------------------------------------------------------------------------------------ service endpoints

describe('service endpoints', () => {
  test('GET /healthz → 200 ok', async () => {
    const res = await api.get('/healthz');
    assert.equal(res.status, 200);
    assert.equal(res.body.status, 'ok');
    assert.equal(res.body.muscles, 43);
    assert.equal(res.body.threads, server.threads);
  });

  test('HEAD /healthz → 200 without a body', async () => {
    const res = await api.call('HEAD', '/healthz');
    assert.equal(res.status, 200);
    assert.equal(res.text, '');
  });

  test('GET /model → 200 with the 43 muscles numbered 1..43', async () => {
    const res = await api.get('/model');
    assert.equal(res.status, 200);
    assert.equal(res.body.muscles.length, 43);
    assert.deepEqual(res.body.muscles.map((m) => m.number), Array.from({ length: 43 }, (_, i) => i + 1));
    assert.equal(new Set(res.body.muscles.map((m) => m.id)).size, 43);
    for (const c of res.body.coordinates) assert.ok(c.range_rad[0] < c.range_rad[1], `range of ${c.id}`);
    for (const m of res.body.muscles) assert.deepEqual(m.coordinates, COORDS.filter((c) => m.coordinates.includes(c)), `coordinates of ${m.id} in coordinate order`);
  });

  test('GET /openapi.yaml → 200 application/yaml, the same document as api/openapi.yaml', async () => {
    const res = await api.get('/openapi.yaml');
    assert.equal(res.status, 200);
    assert.equal(res.contentType, 'application/yaml');
    assert.ok(isDeepStrictEqual(YAML.parse(res.text), YAML.parse(SPEC_TEXT)), `the served contract (${res.text.length} bytes) differs from api/openapi.yaml (${SPEC_TEXT.length} bytes): rebuild lemmm-server`);
  });
});

// ------------------------------------------------------------------------------------------ the bundled trial

describe('the bundled trial (data/trials/winter_gait.json)', () => {
  test('is a valid request for every endpoint', () => {
    for (const p of ['/geometry', '/muscle-state', '/forces']) assertRequestValid(p, TRIAL);
  });

  for (const path of ['/geometry', '/muscle-state', '/forces']) {
    test(`POST ${path} → 200, 43 muscles, ${N_FRAMES} frames in every series, no null or NaN`, async () => {
      const res = await api.call('POST', path, { body: TRIAL_TEXT });
      assert.equal(res.status, 200);
      assert.equal(res.contentType, 'application/json');
      assert.equal(Object.keys(res.body.muscles).length, 43);
      checkComputeResponse(path, TRIAL, res, { frames: N_FRAMES, outputs: DEFAULT_OUTPUTS[path] });
      assert.equal(res.body.speeds_derived, undefined, 'the trial gives every speed');
      assert.deepEqual(Object.keys(res.body.coordinates), [...COORDS, 'patella_angle']);
      if (path === '/forces') {
        const fr = res.body.frames;
        assert.equal(fr.status.length, N_FRAMES);
        assert.deepEqual(Object.keys(fr.residuals), Object.keys(TRIAL.torques), 'one residual series per given torque');
        assert.equal(fr.reserve_torques, undefined, 'no reserves unless asked');
        assert.equal(res.body.units['frames.reserve_torques'], undefined, 'no unit for reserve torques without reserves');
        // Frames that are not optimal are reported in warnings, never silently.
        const infeasible = fr.status.flatMap((s, i) => (s === 'infeasible' ? [i] : []));
        const w = res.body.warnings.find((x) => x.code === 'infeasible_frames');
        assert.deepEqual(w?.frames ?? [], infeasible);
        const unsolved = fr.status.flatMap((s, i) => (s === 'iteration_limit' || s === 'solver_failure' ? [i] : []));
        assert.deepEqual(res.body.warnings.find((x) => x.code === 'unsolved_frames')?.frames ?? [], unsolved);
        // Optimal frames meet their torques.
        for (const [c, r] of Object.entries(fr.residuals)) r.forEach((v, i) => { if (fr.status[i] === 'optimal') assert.ok(Math.abs(v) < 1e-6, `residual ${c}[${i}] = ${v}`); });
      }
    });
  }

  test('POST /forces with reserves → 200 with frames.reserve_torques for the constrained coordinates', async () => {
    const body = { ...TRIAL, outputs: ['force'], options: { reserves: { optimal_torque_Nm: 1 }, criterion: { type: 'activation', exponent: 2 } } };
    assertRequestValid('/forces', body);
    const res = await post('/forces', body);
    assert.equal(res.status, 200);
    checkComputeResponse('/forces', body, res, { frames: N_FRAMES, outputs: ['force'] });
    assert.deepEqual(Object.keys(res.body.frames.reserve_torques), Object.keys(TRIAL.torques));
    assert.equal(res.body.units['frames.reserve_torques'], 'N m');
  });

  test('POST /forces: frames.reserve_torques and its unit are there exactly when reserves are enabled', async () => {
    const cases = [
      [undefined, false],
      [true, true],
      [false, false],
      [{}, true],
      [{ optimal_torque_Nm: 2 }, true],
      [{ enabled: false, optimal_torque_Nm: 2 }, false],
    ];
    for (const [reserves, enabled] of cases) {
      const body = { ...shortTrial(), torques: { knee_angle: [5, 6, 7] }, outputs: [] };
      if (reserves !== undefined) body.options = { reserves };
      assertRequestValid('/forces', body);
      const res = await post('/forces', body);
      const what = `reserves ${JSON.stringify(reserves)}`;
      assert.equal(res.status, 200, `${what}: ${res.text.slice(0, 300)}`);
      checkComputeResponse('/forces', body, res, { frames: 3, outputs: [] });
      assert.deepEqual(Object.keys(res.body.units).filter((k) => k.startsWith('frames.')),
        ['frames.objective', 'frames.max_activation', 'frames.residuals', ...(enabled ? ['frames.reserve_torques'] : [])], `units.frames.* with ${what}`);
      assert.equal('reserve_torques' in res.body.frames, enabled, `frames.reserve_torques with ${what}`);
      if (enabled) assert.deepEqual(Object.keys(res.body.frames.reserve_torques), ['knee_angle']);
    }
  });

  test('derived speeds are reported in speeds_derived and a warning', async () => {
    const { speeds, ...noSpeeds } = TRIAL;
    const body = { ...noSpeeds, outputs: ['mt_shortening_velocity'] };
    const res = await post('/geometry', body);
    assert.equal(res.status, 200);
    checkComputeResponse('/geometry', body, res, { frames: N_FRAMES, outputs: ['mt_shortening_velocity'] });
    assert.deepEqual(res.body.speeds_derived.coordinates, Object.keys(TRIAL.coordinates));
    assert.ok(res.body.warnings.some((w) => w.code === 'speeds_derived'));
  });
});

// ------------------------------------------------------------------------------------------ outputs

describe('outputs', () => {
  for (const path of ['/geometry', '/muscle-state', '/forces']) {
    test(`POST ${path} accepts exactly the quantities the contract lists for it`, async () => {
      for (const q of QUANTITIES) {
        const body = { ...ONE_FRAME_TORQUE, outputs: [q] };
        const res = await post(path, body);
        if (ENDPOINT_QUANTITIES[path].includes(q)) {
          assert.equal(res.status, 200, `${q} on ${path}: ${res.text.slice(0, 200)}`);
          assertRequestValid(path, body);
          checkComputeResponse(path, body, res, { frames: 1, outputs: [q] });
        } else {
          assert.equal(res.status, 422, `${q} on ${path}`);
          assert.deepEqual(pointers(res), ['/outputs/0'], `${q} on ${path}`);
          assertRequestInvalid(path, body);
        }
      }
    });
  }

  test('duplicates are ignored and an empty list returns no quantity', async () => {
    let res = await post('/geometry', { time: [0], outputs: ['mt_length', 'mt_length'] });
    assert.equal(res.status, 200);
    assert.deepEqual(Object.keys(res.body.muscles.soleus), ['mt_length']);
    res = await post('/geometry', { time: [0], outputs: [] });
    assert.equal(res.status, 200);
    assert.deepEqual(Object.keys(res.body.muscles.soleus), []);
  });

  test('options given to /geometry are validated, then ignored with a warning', async () => {
    const res = await post('/geometry', { time: [0], outputs: ['mt_length'], options: { solver: 'ipopt' } });
    assert.equal(res.status, 200);
    assert.deepEqual(res.body.warnings.map((w) => w.code), ['options_ignored']);
  });

  test('Content-Type application/json with parameters is accepted', async () => {
    const res = await api.call('POST', '/geometry', { body: JSON.stringify({ time: [0], outputs: ['mt_length'] }), contentType: 'Application/JSON; charset=utf-8' });
    assert.equal(res.status, 200);
  });
});

// ------------------------------------------------------------------------------------------ invalid trials

// schema: whether the contract's request schema itself rejects the body (false where the rule is one a
// JSON schema cannot state: lengths, ordering, ranges).
const INVALID = [
  { name: 'a non-object body', path: '/geometry', body: [1, 2], status: 422, pointers: [''], schema: true },
  { name: 'missing time', path: '/geometry', body: { coordinates: {} }, status: 422, pointers: ['/time'], schema: true },
  { name: 'time not an array', path: '/geometry', body: { time: 3 }, status: 422, pointers: ['/time'], schema: true },
  { name: 'empty time', path: '/geometry', body: { time: [] }, status: 422, pointers: ['/time'], schema: true },
  { name: 'non-increasing time', path: '/geometry', body: { time: [0, 0.1, 0.1, 0.3] }, status: 422, pointers: ['/time/2'], schema: false },
  { name: 'decreasing time', path: '/muscle-state', body: { time: [0, 0.2, 0.1] }, status: 422, pointers: ['/time/2'], schema: false },
  { name: 'a string in time', path: '/geometry', body: { time: [0, 'a', 2] }, status: 422, pointers: ['/time/1'], schema: true },
  { name: 'a string in a coordinate series', path: '/geometry', body: { time: [0, 0.1, 0.2], coordinates: { knee_angle: [0, 'x', 0] } }, status: 422, pointers: ['/coordinates/knee_angle/1'], schema: true },
  { name: 'null in a torque series', path: '/forces', body: { ...shortTrial(), torques: { knee_angle: [1, null, 1] } }, status: 422, pointers: ['/torques/knee_angle/1'], schema: true },
  { name: 'a series length mismatch', path: '/geometry', body: { time: [0, 0.1, 0.2], coordinates: { hip_flexion: [0, 0.1] } }, status: 422, pointers: ['/coordinates/hip_flexion'], schema: false },
  { name: 'a torque series length mismatch', path: '/forces', body: { time: [0, 0.1], torques: { knee_angle: [100] } }, status: 422, pointers: ['/torques/knee_angle'], schema: false },
  { name: 'a series that is not an array', path: '/geometry', body: { time: [0, 0.1], coordinates: { knee_angle: 0 } }, status: 422, pointers: ['/coordinates/knee_angle'], schema: true },
  // Formerly also reported a spurious missing speed at /speeds/knee_angle.
  { name: 'a single-frame series that is not an array (one error only)', path: '/geometry', body: { time: [0], coordinates: { knee_angle: 0 } }, status: 422, pointers: ['/coordinates/knee_angle'], schema: true },
  { name: 'coordinates not an object', path: '/geometry', body: { time: [0], coordinates: [] }, status: 422, pointers: ['/coordinates'], schema: true },
  { name: 'an unknown coordinate key', path: '/geometry', body: { time: [0, 0.1, 0.2], coordinates: { knee: [0, 0, 0] } }, status: 422, pointers: ['/coordinates/knee'], schema: true },
  { name: 'an unknown speed key', path: '/geometry', body: { time: [0, 0.1], speeds: { patella_angle: [0, 0] } }, status: 422, pointers: ['/speeds/patella_angle'], schema: true },
  { name: 'an unknown torque key (mtp_angle)', path: '/forces', body: { time: [0, 0.1, 0.2], torques: { mtp_angle: [0, 0, 0] } }, status: 422, pointers: ['/torques/mtp_angle'], schema: true },
  { name: 'torques not an object', path: '/forces', body: { time: [0, 0.1], torques: [1] }, status: 422, pointers: ['/torques'], schema: true },
  { name: 'an unknown top-level key', path: '/geometry', body: { time: [0, 0.1, 0.2], foo: 1 }, status: 422, pointers: ['/foo'], schema: true },
  { name: 'a key that needs pointer escaping', path: '/geometry', body: { time: [0], 'a/b~c': 1 }, status: 422, pointers: ['/a~1b~0c'], schema: true },
  { name: 'an unknown units.angle', path: '/geometry', body: { time: [0, 0.1, 0.2], units: { angle: 'grad' } }, status: 422, pointers: ['/units/angle'], schema: true },
  { name: 'an unknown units key', path: '/geometry', body: { time: [0], units: { time: 's' } }, status: 422, pointers: ['/units/time'], schema: true },
  { name: 'units not an object', path: '/geometry', body: { time: [0], units: 'deg' }, status: 422, pointers: ['/units'], schema: true },
  { name: 'an unknown foot_angles', path: '/geometry', body: { time: [0, 0.1, 0.2], foot_angles: 'shank' }, status: 422, pointers: ['/foot_angles'], schema: true },
  { name: 'a coordinate out of range (rad)', path: '/geometry', body: { time: [0, 0.1, 0.2], coordinates: { knee_angle: [0, 1.0, 0] } }, status: 422, pointers: ['/coordinates/knee_angle/1'], schema: false },
  { name: 'a coordinate out of range (deg)', path: '/muscle-state', body: { time: [0], units: { angle: 'deg' }, coordinates: { hip_flexion: [125] }, speeds: { hip_flexion: [0] } }, status: 422, pointers: ['/coordinates/hip_flexion/0'], schema: false },
  { name: 'a film-plane angle beyond 90 degrees', path: '/geometry', body: { time: [0], foot_angles: 'film', coordinates: { ankle_angle: [1.6] }, speeds: { ankle_angle: [0] } }, status: 422, pointers: ['/coordinates/ankle_angle/0'], schema: false },
  { name: 'a speed for a coordinate not given', path: '/geometry', body: { time: [0, 0.1], speeds: { knee_angle: [0, 0] } }, status: 422, pointers: ['/speeds/knee_angle'], schema: false },
  { name: 'a single frame without the speed of a given coordinate', path: '/geometry', body: { time: [0], coordinates: { knee_angle: [-0.5] } }, status: 422, pointers: ['/speeds/knee_angle'], schema: false },
  { name: '/forces without torques', path: '/forces', body: { time: [0, 0.1, 0.2] }, status: 422, pointers: ['/torques'], schema: true },
  { name: '/forces with empty torques', path: '/forces', body: { time: [0, 0.1, 0.2], torques: {} }, status: 422, pointers: ['/torques'], schema: true },
  { name: 'an unknown output', path: '/geometry', body: { time: [0, 0.1, 0.2], outputs: ['bogus'] }, status: 422, pointers: ['/outputs/0'], schema: true },
  { name: 'a non-string output', path: '/muscle-state', body: { time: [0], outputs: ['mt_length', 3] }, status: 422, pointers: ['/outputs/1'], schema: true },
  { name: 'outputs not an array', path: '/geometry', body: { time: [0], outputs: 'mt_length' }, status: 422, pointers: ['/outputs'], schema: true },
  { name: 'options not an object', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: [] }, status: 422, pointers: ['/options'], schema: true },
  { name: 'an unknown option', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { tolerance: 1 } }, status: 422, pointers: ['/options/tolerance'], schema: true },
  { name: 'a criterion exponent above 10', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { criterion: { exponent: 11 } } }, status: 422, pointers: ['/options/criterion/exponent'], schema: true },
  { name: 'a criterion exponent below 1', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { criterion: { exponent: 0.5 } } }, status: 422, pointers: ['/options/criterion/exponent'], schema: true },
  { name: 'an unknown criterion type', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { criterion: { type: 'energy' } } }, status: 422, pointers: ['/options/criterion/type'], schema: true },
  { name: 'an exponent with the minmax criterion', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { criterion: { type: 'minmax', exponent: 2 } } }, status: 422, pointers: ['/options/criterion/exponent'], schema: true },
  { name: 'an unknown solver', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { solver: 'cplex' } }, status: 422, pointers: ['/options/solver'], schema: true },
  { name: 'bad reserves', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { reserves: { enabled: 3, optimal_torque_Nm: -1, foo: 1 } } }, status: 422, pointers: ['/options/reserves/enabled', '/options/reserves/foo', '/options/reserves/optimal_torque_Nm'], schema: true },
  { name: 'reserves neither boolean nor object', path: '/forces', body: { ...ONE_FRAME_TORQUE, options: { reserves: 'yes' } }, status: 422, pointers: ['/options/reserves'], schema: true },
  // Input limits (Trial): |speed| <= 1000 rad/s, |torque| <= 1e5 N m, |time| <= 1e6 s, time step >= 1e-6 s.
  { name: 'a speed above 1000 rad/s', path: '/muscle-state', body: shortTrial({ speeds: { hip_flexion: [2, 2, 2], knee_angle: [-5, 1000.5, -5], ankle_angle: [-1, -1, -1] } }), status: 422, pointers: ['/speeds/knee_angle/1'], schema: true },
  { name: 'a speed below -1000 rad/s', path: '/geometry', body: shortTrial({ speeds: { hip_flexion: [2, 2, -1001], knee_angle: [-5, -5, -5], ankle_angle: [-1, -1, -1] } }), status: 422, pointers: ['/speeds/hip_flexion/2'], schema: true },
  { name: 'a speed above 1000 rad/s given in deg/s', path: '/geometry', body: { time: [0], units: { angle: 'deg' }, coordinates: { knee_angle: [-30] }, speeds: { knee_angle: [-57296] } }, status: 422, pointers: ['/speeds/knee_angle/0'], schema: true },
  { name: 'a film-plane rate above 1000 rad/s', path: '/geometry', body: { time: [0], foot_angles: 'film', coordinates: { ankle_angle: [0.1] }, speeds: { ankle_angle: [1200] } }, status: 422, pointers: ['/speeds/ankle_angle/0'], schema: true },
  // Formerly a 200 with NaN dynamic forces serialised as null.
  { name: 'a speed of 1e308 rad/s', path: '/forces', body: { time: [0], coordinates: { knee_angle: [-0.5] }, speeds: { knee_angle: [1e308] }, torques: { knee_angle: [1] }, outputs: ['dynamic_force'] }, status: 422, pointers: ['/speeds/knee_angle/0'], schema: true },
  { name: 'a torque above 1e5 N m', path: '/forces', body: { ...shortTrial(), torques: { knee_angle: [5, 100001, 5] } }, status: 422, pointers: ['/torques/knee_angle/1'], schema: true },
  { name: 'a torque below -1e5 N m (validated by /geometry too)', path: '/geometry', body: { time: [0, 0.1], torques: { hip_flexion: [-2e5, 0] } }, status: 422, pointers: ['/torques/hip_flexion/0'], schema: true },
  { name: 'a time beyond 1e6 s', path: '/geometry', body: { time: [0, 1e6, 1000000.5] }, status: 422, pointers: ['/time/2'], schema: true },
  { name: 'a time before -1e6 s', path: '/muscle-state', body: { time: [-2e6, 0] }, status: 422, pointers: ['/time/0'], schema: true },
  { name: 'a time step below 1e-6 s', path: '/geometry', body: { time: [0, 0.5, 0.5000005, 1] }, status: 422, pointers: ['/time/2'], schema: false },
  // Formerly a 200 with infinite derived speeds serialised as null.
  { name: 'time steps of 1e-310 s', path: '/geometry', body: { time: [0, 1e-310, 2e-310], coordinates: { knee_angle: [-0.5, -0.4, -0.5] }, outputs: ['mt_shortening_velocity'] }, status: 422, pointers: ['/time/1', '/time/2'], schema: false },
  {
    name: 'several limits at once (all listed)',
    path: '/forces',
    body: { time: [0, 1e-7], coordinates: { knee_angle: [-0.5, -0.5] }, speeds: { knee_angle: [2000, -2000] }, torques: { knee_angle: [1e6, 0] } },
    status: 422,
    pointers: ['/speeds/knee_angle/0', '/speeds/knee_angle/1', '/torques/knee_angle/0', '/time/1'],
    schema: true,
  },
  {
    name: 'several problems at once (all listed)',
    path: '/forces',
    body: { time: [0, 0.1, 0.1], coordinates: { knee_angle: [0, 'x', 0], knee: [0, 0, 0] }, foo: 1 },
    status: 422,
    pointers: ['/foo', '/time/2', '/coordinates/knee', '/coordinates/knee_angle/1', '/torques'],
    schema: true,
  },
];

describe('invalid trials → 422 with the offending pointers', () => {
  for (const c of INVALID) {
    test(`POST ${c.path}: ${c.name} → ${c.status} at ${c.pointers.map((p) => JSON.stringify(p)).join(', ')}`, async () => {
      const res = await post(c.path, c.body);
      assert.equal(res.status, c.status, res.text.slice(0, 300));
      assert.equal(res.contentType, 'application/problem+json');
      assert.deepEqual(pointers(res), c.pointers);
      if (c.schema) assertRequestInvalid(c.path, c.body);
      else assertRequestValid(c.path, c.body);
    });
  }

  test('POST /geometry: more than 50 problems → 422 listing the first 50, detail gives the total', async () => {
    const time = Array.from({ length: 60 }, (_, i) => i / 100);
    const res = await post('/geometry', { time, coordinates: { knee_angle: time.map(() => 'x') } });
    assert.equal(res.status, 422);
    assert.equal(res.body.errors.length, 50);
    assert.deepEqual(pointers(res), time.slice(0, 50).map((_, i) => `/coordinates/knee_angle/${i}`));
    assert.match(res.body.detail, /60 problems/);
  });
});

describe('input limits are inclusive', () => {
  // The largest values the limits allow are accepted by the server and by the contract's schemas.
  const AT_LIMITS = [
    { name: 'times of ±1e6 s and a time step of exactly 1e-6 s', path: '/geometry', body: { time: [-1e6, 0, 1e-6, 1e6], outputs: ['mt_length'] } },
    { name: 'speeds of ±1000 rad/s', path: '/muscle-state', body: { time: [0], coordinates: { hip_flexion: [0.1], knee_angle: [-0.5] }, speeds: { hip_flexion: [-1000], knee_angle: [1000] }, outputs: ['dynamic_force'] } },
    { name: 'a speed of 1000 rad/s given in deg/s', path: '/geometry', body: { time: [0], units: { angle: 'deg' }, coordinates: { knee_angle: [-30] }, speeds: { knee_angle: [57295.77951308232] }, outputs: ['mt_shortening_velocity'] } },
    { name: 'a speed above 1000 but below the limit in deg/s', path: '/geometry', body: { time: [0], units: { angle: 'deg' }, coordinates: { knee_angle: [-30] }, speeds: { knee_angle: [-50000] }, outputs: ['mt_shortening_velocity'] } },
    { name: 'torques of ±1e5 N m', path: '/forces', body: { time: [0, 0.01], torques: { knee_angle: [1e5, -1e5] }, outputs: ['force'] } },
  ];
  for (const c of AT_LIMITS) {
    test(`POST ${c.path}: ${c.name} → 200`, async () => {
      assertRequestValid(c.path, c.body);
      const res = await post(c.path, c.body);
      assert.equal(res.status, 200, res.text.slice(0, 300));
      checkComputeResponse(c.path, c.body, res, { frames: c.body.time.length, outputs: c.body.outputs });
    });
  }
});

// ------------------------------------------------------------------------------------------ transport errors

describe('transport errors', () => {
  // Malformed JSON: one error at the pointer of the value being read where parsing broke.
  const MALFORMED = [
    { name: 'a body cut short inside an array', path: '/forces', text: '{"time": [0.0, ', pointer: '/time/1' },
    { name: 'NaN (not JSON) in a coordinate series', path: '/geometry', text: '{"time":[0,0.1],"coordinates":{"knee_angle":[0,NaN]}}', pointer: '/coordinates/knee_angle/1' },
    { name: 'a bad literal in a torque series', path: '/forces', text: '{"time": [0, 1], "torques": {"knee_angle": [0, tru', pointer: '/torques/knee_angle/1' },
    { name: 'nested arrays under a key that needs escaping', path: '/geometry', text: '{"a/b": [[1, 2], [3, x', pointer: '/a~1b/1/1' },
    { name: 'a body that is not JSON at all', path: '/muscle-state', text: 'not json', pointer: '' },
    { name: 'an empty body', path: '/geometry', text: '', pointer: '' },
    { name: 'something after a complete JSON value', path: '/geometry', text: '{"time":[0]} trailing', pointer: '' },
  ];
  for (const c of MALFORMED) {
    test(`POST ${c.path}: malformed JSON, ${c.name} → 400 at ${JSON.stringify(c.pointer)}`, async () => {
      const res = await api.call('POST', c.path, { body: c.text });
      assert.equal(res.status, 400, res.text.slice(0, 300));
      assert.equal(res.contentType, 'application/problem+json');
      assert.equal(res.body.title, 'Malformed JSON');
      assert.deepEqual(pointers(res), [c.pointer]);
      assert.match(res.body.detail, /line 1, column \d+/);
    });
  }

  // A number no double can hold is a value problem (422), at its pointer, and the only error listed.
  const OVERFLOW = [
    { path: '/geometry', text: '{"time":[0,0.1,0.2],"coordinates":{"knee_angle":[0,1e400,0]}}', pointer: '/coordinates/knee_angle/1' },
    { path: '/forces', text: '{"time":[0],"torques":{"knee_angle":[-1e400]}}', pointer: '/torques/knee_angle/0' },
    { path: '/muscle-state', text: '{"time":[0, 0.1, 0.1],"speeds":{"knee_angle":[0, 1E+999, 0]}}', pointer: '/speeds/knee_angle/1' },
  ];
  for (const c of OVERFLOW) {
    test(`POST ${c.path}: a number beyond double range → 422 at ${c.pointer} only`, async () => {
      const res = await api.call('POST', c.path, { body: c.text });
      assert.equal(res.status, 422, res.text.slice(0, 300));
      assert.equal(res.contentType, 'application/problem+json');
      assert.equal(res.body.title, 'The trial is not valid');
      assert.deepEqual(pointers(res), [c.pointer]);
    });
  }

  test('POST /geometry: Content-Type text/plain → 415', async () => {
    const res = await api.call('POST', '/geometry', { body: JSON.stringify(shortTrial()), contentType: 'text/plain' });
    assert.equal(res.status, 415);
    assert.equal(res.contentType, 'application/problem+json');
    assert.deepEqual(pointers(res), []);
  });

  test('POST /muscle-state: no Content-Type → 415', async () => {
    const res = await api.call('POST', '/muscle-state', { body: JSON.stringify(shortTrial()), contentType: null });
    assert.equal(res.status, 415);
  });

  test('POST /forces: a body over the limit → 413, and the connection is closed', async () => {
    // A valid trial padded with whitespace to 64 KiB over the limit: only its size is wrong. (On a socket
    // of its own: the server answers from the Content-Length and closes without reading the body.)
    const body = TRIAL_TEXT + ' '.repeat(server.maxBodyBytes + 65536 - TRIAL_TEXT.length);
    assert.ok(body.length > server.maxBodyBytes, `the padded body (${body.length} bytes) exceeds --max-body-bytes ${server.maxBodyBytes}`);
    const res = await api.send('POST', '/forces', { headers: { 'content-type': 'application/json', connection: 'keep-alive' }, body, waitClose: 3000 });
    assert.equal(res.status, 413);
    assert.equal(res.contentType, 'application/problem+json');
    assert.equal(res.body.title, 'Payload too large');
    assert.match(res.body.detail, new RegExp(`limit of ${server.maxBodyBytes} bytes`));
    assert.ok(res.closed, 'the server closes the connection after refusing an unread body');
  });

  // 411: the body must announce its length; checked before the body is read and before anything else.
  function assertLengthRequired(res) {
    assert.equal(res.status, 411, `answered ${res.status}: ${res.text.slice(0, 200)}`);
    assert.equal(res.contentType, 'application/problem+json');
    assert.equal(res.body.title, 'Length required');
    assert.deepEqual(pointers(res), []);
  }

  test('POST /forces: no Content-Length → 411 at once (not after the read timeout)', async () => {
    const t0 = Date.now();
    const res = await api.raw('POST', '/forces', 'POST /forces HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nConnection: close\r\n\r\n');
    assertLengthRequired(res);
    assert.ok(Date.now() - t0 < 2500, `answered after ${Date.now() - t0} ms (the server's read timeout is 5 s)`);
  });

  // Chunked bodies are read by the server with the same size limit as Content-Length bodies.
  test('POST /forces: a chunked valid trial → 200', async () => {
    const res = await api.chunked('/forces', [TRIAL_TEXT.slice(0, 5000), TRIAL_TEXT.slice(5000)]);
    assert.equal(res.status, 200, res.text.slice(0, 200));
    assert.equal(Object.keys(res.body.muscles).length, 43);
  });

  test('POST /forces: a chunked body over the size limit → 413', async () => {
    const padding = ' '.repeat(server.maxBodyBytes + 1024);
    assert.ok(TRIAL_TEXT.length + padding.length > server.maxBodyBytes);
    const res = await api.chunked('/forces', [TRIAL_TEXT, padding]);
    assert.equal(res.status, 413, res.text.slice(0, 200));
    assert.equal(res.contentType, 'application/problem+json');
  });

  test('POST /geometry: a chunked body with Content-Type text/plain → 415', async () => {
    const res = await api.chunked('/geometry', [JSON.stringify(shortTrial())], 'text/plain');
    assert.equal(res.status, 415, res.text.slice(0, 200));
  });

  test('POST /nope: a chunked POST to an unknown path → 404 (its body drained, not answered)', async () => {
    const res = await api.chunked('/nope', ['{}']);
    assert.equal(res.status, 404, res.text.slice(0, 200));
    assert.equal(res.contentType, 'application/problem+json');
  });

  test('GET /nope: an unknown path → 404', async () => {
    const res = await api.get('/nope');
    assert.equal(res.status, 404);
    assert.equal(res.contentType, 'application/problem+json');
  });

  test('GET /forces: a method the path does not support → 405 with Allow: POST, OPTIONS', async () => {
    const res = await api.get('/forces');
    assert.equal(res.status, 405);
    assert.equal(res.headers.get('allow'), 'POST, OPTIONS');
    assert.equal(res.body.title, 'Method not allowed');
  });

  test('DELETE /healthz → 405 with Allow: GET, HEAD, OPTIONS; PUT /model → 405 with POST allowed too', async () => {
    let res = await api.call('DELETE', '/healthz');
    assert.equal(res.status, 405);
    assert.equal(res.headers.get('allow'), 'GET, HEAD, OPTIONS');
    res = await api.call('PUT', '/model', { json: {} });
    assert.equal(res.status, 405);
    assert.equal(res.headers.get('allow'), 'GET, HEAD, POST, OPTIONS');
  });

  test('OPTIONS on a listed path → 204 with Allow; on an unknown path → 404', async () => {
    let res = await api.call('OPTIONS', '/forces');
    assert.equal(res.status, 204);
    assert.equal(res.headers.get('allow'), 'POST, OPTIONS');
    assert.equal(res.text, '');
    res = await api.call('OPTIONS', '/metrics');
    assert.equal(res.headers.get('allow'), 'GET, HEAD, OPTIONS');
    res = await api.call('OPTIONS', '/nope');
    assert.equal(res.status, 404);
  });
});

// ------------------------------------------------------------------------------------------ known deviations

// Server bugs found by this suite, now fixed; kept as regression tests.
/** Runs fn; a failure is rethrown with its message only (the raw-socket helpers' stack traces say nothing new). */
async function known(fn) {
  try {
    await fn();
  } catch (e) {
    const err = new Error(String(e.message).split('\n').slice(0, 8).join('\n'));
    err.stack = `Error: ${err.message}`;
    throw err;
  }
}

/** The status codes of the HTTP/1.1 answers in `text`, one after the other (each framed by its Content-Length). */
function statusesOf(text) {
  const out = [];
  let at = 0;
  while (at < text.length) {
    const sep = text.indexOf('\r\n\r\n', at);
    const m = /^HTTP\/1\.[01] (\d{3})/.exec(text.slice(at, at + 16));
    if (sep < 0 || !m) break;
    out.push(Number(m[1]));
    const len = /\r\ncontent-length:\s*(\d+)/i.exec(text.slice(at, sep));
    at = sep + 4 + (len ? Number(len[1]) : 0);
  }
  return out;
}

/**
 * Writes `first` on a fresh connection, waits for the server's first answer, then writes `then` on the same
 * connection and collects whatever else the server sends for `waitMs` (or until it closes the connection).
 */
function rawExchange(first, then, waitMs = 800) {
  const url = new URL(server.baseUrl);
  return new Promise((resolve, reject) => {
    let buf = '';
    let sentThen = false;
    let timer;
    const sock = net.connect({ host: url.hostname, port: Number(url.port) }, () => sock.write(first));
    const done = () => {
      clearTimeout(timer);
      sock.destroy();
      resolve({ text: buf, statuses: statusesOf(buf) });
    };
    sock.setTimeout(10000, () => sock.destroy(new Error('no answer within 10 s')));
    sock.on('data', (c) => {
      buf += c.toString('latin1');
      if (!sentThen && buf.includes('\r\n\r\n')) {
        sentThen = true;
        sock.write(then, () => {});
        timer = setTimeout(done, waitMs);
      }
    });
    sock.on('end', () => (sentThen ? done() : resolve({ text: buf, statuses: statusesOf(buf) })));
    sock.on('error', (e) => (sentThen ? done() : reject(e)));
  });
}

describe('hardening: refused bodies, pointers and limits (each was a server bug)', () => {
  test('POST /geometry: a limit error after a non-number in the same series names its own element', () => known(async () => {
    const res = await post('/geometry', { time: [0, 0.1], coordinates: { knee_angle: [-0.5, -0.5] }, speeds: { knee_angle: ['x', 2000] } });
    assert.equal(res.status, 422);
    assert.deepEqual(pointers(res), ['/speeds/knee_angle/0', '/speeds/knee_angle/1']);
  }));

  test('POST /forces: a chunked body holding a request is read as the body, never answered as a request', () => known(async () => {
    const inner = 'GET /healthz HTTP/1.1\r\nHost: localhost\r\n\r\n';
    const { statuses, text } = await rawExchange(
      'POST /forces HTTP/1.1\r\nHost: localhost\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n' +
        `${inner.length.toString(16)}\r\n${inner}\r\n0\r\n\r\n`,
      '',
    );
    assert.deepEqual(statuses, [400], text.slice(0, 300));  // "GET /healthz ..." is not JSON
  }));

  test('POST /forces: a huge options.reserves.optimal_torque_Nm does not give null results', () => known(async () => {
    const res = await post('/forces', { time: [0], torques: { knee_angle: [5] }, outputs: ['force'], options: { reserves: { optimal_torque_Nm: 1e300 } } });
    // A 422 (the bound refuses it) or a 200 whose numbers are all finite; a 5xx is the regression.
    assert.ok(res.status === 422 || res.status === 200, `status ${res.status}: ${JSON.stringify(res.body).slice(0, 300)}`);
    if (res.status === 200) assert.deepEqual(nonFinite(res.body).slice(0, 5), []);
  }));

  test('POST /geometry: a body that is not JSON is a 400 even when a number in it overflows first', () => known(async () => {
    const res = await api.call('POST', '/geometry', { body: '{"time": [0, 1e400, x' });
    assert.equal(res.status, 400, res.text.slice(0, 200));
  }));
});
