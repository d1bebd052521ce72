// node watchdog.mjs PARENT_PID CHILD_PID: kills CHILD_PID (a lemmm-server started by the tests) as soon as
// PARENT_PID is gone (exited, killed, or a zombie waiting to be reaped), then exits. Exits at once when the
// child is gone too.
import { readFileSync } from 'node:fs';

const [parent, child] = process.argv.slice(2).map(Number);
const alive = (pid) => {
  try {
    process.kill(pid, 0);
  } catch (e) {
    return e.code === 'EPERM';
  }
  try {
    // "pid (comm) S ...": a zombie (Z) or dead (X) process is gone for our purpose.
    const stat = readFileSync(`/proc/${pid}/stat`, 'utf8');
    return !/^\S+ \(.*\) [ZX]/s.test(stat);
  } catch {
    return true; // no /proc: trust kill(0)
  }
};
const timer = setInterval(() => {
  if (!alive(child)) process.exit(0);
  if (!alive(parent)) {
    try { process.kill(child, 'SIGKILL'); } catch { /* gone */ }
    process.exit(0);
  }
}, 250);
process.on('SIGTERM', () => { clearInterval(timer); process.exit(0); });
