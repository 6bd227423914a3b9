// graspscope serve: how many points the page draws while the camera moves. The budget follows
// the measured frame time as the window's does (engine/scene/level_of_detail.cpp, the same
// steps and band), and the subset is a prefix of one progressive order of the cloud, so any
// budget is drawn from one buffer without rebuilding it.

/** The limits of the moving budget: the window's, with the page's own frame target. */
export const kPageBudgetLimits = {
  min: 4000,  // never fewer (a sparse cloud stops reading as a scene)
  // The page's drawing aims below the 16.7 ms of a 60 Hz frame: the browser still composites
  // the canvas into the page afterwards (about 3 ms in software on two cores).
  targetMs: 12,
};

/** engine nextPointBudget: the next moving frame's budget after one of `frameMs` under `budget`. */
export function nextPointBudget(budget, points, frameMs, limits) {
  if (points > 0) budget = Math.min(budget, points);
  const clampBudget = (b) => Math.min(Math.max(Math.round(b), limits.min), Math.max(limits.min, limits.max));
  if (!(frameMs > 0) || !(limits.targetMs > 0)) return clampBudget(budget);
  const ratio = limits.targetMs / frameMs;
  if (ratio > 1 / 1.05 && ratio < 1.25) return clampBudget(budget);
  const factor = Math.min(Math.max(ratio < 1 ? 0.5 + 0.5 * ratio : 1 + 0.25 * (ratio - 1), 0.5), 1.25);
  return clampBudget(budget * factor);
}

/** A permutation of 0..n-1 whose every prefix is spread evenly over the cloud's order: the
 *  indices in bit-reversed order (van der Corput), those past n skipped. A Kinect cloud is
 *  stored row by row, so a prefix thins the image evenly instead of dropping its bottom. */
export function progressiveOrder(n) {
  const order = new Uint32Array(n);
  let bits = 0;
  while ((1 << bits) < n) ++bits;
  for (let i = 0, k = 0; k < n; ++i) {
    let r = 0;
    for (let b = 0, v = i; b < bits; ++b, v >>= 1) r = (r << 1) | (v & 1);
    if (r < n) order[k++] = r;
  }
  return order;
}

/** `array`'s `width`-wide records in `order`. */
export function permuted(array, width, order) {
  if (!array) return null;
  const out = new array.constructor(order.length * width);
  for (let i = 0; i < order.length; ++i)
    for (let c = 0, j = order[i] * width; c < width; ++c) out[i * width + c] = array[j + c];
  return out;
}
