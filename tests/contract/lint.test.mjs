// Lints api/openapi.yaml with Redocly CLI (the `recommended` ruleset as configured in redocly.yaml):
// any error fails the suite; warnings are printed.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const spec = path.resolve(here, '../../api/openapi.yaml');
const cli = path.join(here, 'node_modules/@redocly/cli/bin/cli.js');

test('api/openapi.yaml passes `redocly lint` without errors', () => {
  assert.ok(existsSync(cli), `Redocly CLI not installed: run npm ci in ${here}`);
  const r = spawnSync(process.execPath, [cli, 'lint', spec, '--config', path.join(here, 'redocly.yaml'), '--format', 'stylish'], {
    encoding: 'utf8',
    timeout: 120000,
    env: { ...process.env, REDOCLY_TELEMETRY: 'off', REDOCLY_SUPPRESS_UPDATE_NOTICE: 'true', NO_COLOR: '1', CI: 'true' },
  });
  const out = `${r.stdout ?? ''}${r.stderr ?? ''}`.split('\n').filter((l) => !/[║╔╚]/.test(l)).join('\n').trim();
  assert.equal(r.error, undefined, `could not run redocly: ${r.error?.message}`);
  assert.equal(r.status, 0, `redocly lint failed:\n${out}`);
  if (/warning/i.test(out)) console.log(out);
});
