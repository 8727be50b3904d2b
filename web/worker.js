// rprpr's web worker: heavy work the page hands off (the planner), so that the page keeps
// drawing while it runs. It loads a second instance of the same module (rprpr_bg.wasm) and
// answers each message {id, job, input} with {id, output}, or {id, error} if the job failed.
import init, { run_job } from "./rprpr.js";

const ready = init();

onmessage = async (event) => {
  const { id, job, input } = event.data;
  try {
    await ready;
    postMessage({ id, output: run_job(job, input) });
  } catch (error) {
    postMessage({ id, error: String(error && error.stack ? error.stack : error) });
  }
};
