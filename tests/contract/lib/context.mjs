// The server the tests talk to: LEMMM_BASE_URL when run.mjs has started one, else a server of our own
// started from LEMMM_SERVER (so `node --test` works on its own too).
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { startServer, DEFAULT_MAX_BODY_BYTES } from './server.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const REPO_ROOT = path.resolve(here, '../../..');
export const TRIAL_PATH = path.join(REPO_ROOT, 'data/trials/winter_gait.json');
export const TRIAL_TEXT = readFileSync(TRIAL_PATH, 'utf8');
export const TRIAL = JSON.parse(TRIAL_TEXT);

export async function serverForTests() {
  if (process.env.LEMMM_BASE_URL) {
    return {
      baseUrl: process.env.LEMMM_BASE_URL.replace(/\/$/, ''),
      maxBodyBytes: Number(process.env.LEMMM_MAX_BODY_BYTES ?? DEFAULT_MAX_BODY_BYTES),
      threads: Number(process.env.LEMMM_THREADS ?? 2),
      stop: async () => {},
      log: () => '(server started by run.mjs)',
    };
  }
  const s = await startServer({ server: process.env.LEMMM_SERVER });
  return { ...s, threads: 2 };
}
