// graspscope serve: how many points the page draws while the camera moves. The budget follows
// the measured frame time as the window's does (engine/scene/level_of_detail.cpp, the same
// steps and band), and the subset is a prefix of one shuffled order of the cloud, so any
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

/** engine movingPointSize: a subset of one point in `thinning` drawn √thinning times larger
 *  (at most kMaxMovingGrowth times), so it still covers the surfaces it samples. */
export const kMaxMovingGrowth = 3;
export function movingPointSize(size, thinning) {
  if (!(thinning > 1)) return size;
  return size * Math.min(Math.sqrt(thinning), kMaxMovingGrowth);
}

/** A permutation of 0..n-1 whose every prefix is a uniform sample of the cloud: a shuffle
 *  with a fixed seed (the same order in every tab). A regular pattern (every k-th point, or
 *  bit-reversed indices) beats against a sensor cloud's rows and draws stripes while moving. */
export function progressiveOrder(n) {
  const order = new Uint32Array(n);
  for (let i = 0; i < n; ++i) order[i] = i;
  let state = 0x9e3779b9;
  const next = () => {  // mulberry32
    state = (state + 0x6d2b79f5) | 0;
    let t = Math.imul(state ^ (state >>> 15), 1 | state);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  for (let i = n - 1; i > 0; --i) {
    const j = Math.floor(next() * (i + 1));
    const v = order[i]; order[i] = order[j]; order[j] = v;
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
