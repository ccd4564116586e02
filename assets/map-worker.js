// A design map's worker (src/app/workers.rs starts it, src/web.rs's MapWorker computes). The page
// sends the compiled module once, then each map as { job, model, numbers, share, of }; the worker
// answers with its share's cells as records, a slice of time at a time, coarse first, and marks
// its last message. A newer map replaces the one being computed between two slices.
import init, { MapWorker } from './tandem.js';

let ready = null;
let current = null;
// Zero-delay turns between slices (setTimeout would wait 4 ms), so a new map gets in; one
// turn waits at a time, whichever map is current when it comes.
const turn = new MessageChannel();
let waiting = false;
turn.port1.onmessage = () => {
  waiting = false;
  slice();
};
function next() {
  if (!waiting) {
    waiting = true;
    turn.port2.postMessage(null);
  }
}

function slice() {
  const task = current;
  if (!task) return;
  try {
    const records = new Float64Array(task.worker.advance(12));
    const last = task.worker.exhausted();
    self.postMessage({ job: task.job, records, last }, [records.buffer]);
    if (last) {
      task.worker.free();
      current = null;
    } else {
      next();
    }
  } catch (error) {
    current = null;
    self.postMessage({ job: task.job, error: String(error), last: true });
  }
}

self.onmessage = ({ data }) => {
  if (data.module) ready = init({ module_or_path: data.module });
  if (data.numbers === undefined || !ready) return;
  ready
    .then(() => {
      if (current) current.worker.free();
      current = null; // not the freed one, should the constructor throw
      current = { job: data.job, worker: new MapWorker(data.model, data.numbers, data.share, data.of) };
      next();
    })
    .catch((error) => self.postMessage({ job: data.job, error: String(error), last: true }));
};
