// graspscope serve: the page's frames. While the camera moves the page draws a subset whose size
// follows the measured frame time, as the window's does (level_of_detail.js), starting from
// 40,000 points (software WebGL draws about 3 million points a second on two cores). The exact
// picture follows when a drag ends, or once the wheel has rested about two frames (the window:
// the first frame without a move). The loop keeps its state on the tab (`dirty`, `drawnExact`,
// `movingBudget`, `stats.frames`), where tests and the curious read it.

import { kPageBudgetLimits, nextPointBudget } from "/static/level_of_detail.js";

const kFirstMovingBudget = 40000, kRestMs = 30, kMeasureEvery = 6, kSubsetsAfterMs = 400;
const onePixel = new Uint8Array(4);

export class FrameLoop {
  /** Draws `tab`'s picture into its scene, writes the points drawn into `statsElement`, and
   *  calls `onRest` after every exact frame. */
  constructor(tab, statsElement, onRest) {
    this.tab = tab;
    this.statsElement = statsElement;
    this.onRest = onRest;
    Object.assign(tab, { dirty: false, drawnExact: false, movingBudget: kFirstMovingBudget });
    this.lastMove = 0;
    this.movesDrawn = 0;
    this.stopped = false;
    this.restTimer = null;
    this.wasMoving = false;
    this.movingFrames = 0;
    this.recentMs = [];
    this.warming = false;
  }

  /** A frame at the next animation frame (one, however often asked). */
  redraw() {
    if (this.tab.dirty) return;
    this.tab.dirty = true;
    requestAnimationFrame(() => {
      if (this.tab.dirty) this.drawFrame();
    });
  }

  /** The camera moved: a moving frame. */
  moveCamera(camera) {
    const tab = this.tab;
    tab.moves++;
    this.stopped = false;
    tab.camera = camera;
    tab.view = camera.toView();
    this.lastMove = performance.now();
    this.redraw();
  }

  /** The camera stopped (a drag ended): the exact picture now, not after the rest delay. */
  release() {
    this.stopped = true;
    clearTimeout(this.restTimer);
    this.drawExactNow();
  }

  // The exact picture at once, not at the next animation frame: the software GPU starts on it
  // up to a frame sooner (the canvas shows it at the next frame either way).
  drawExactNow() {
    this.tab.dirty = true;
    this.drawFrame();
  }

  // A frame is a moving one when the camera moved since the last frame and no drag ended: a
  // slow frame (a loaded machine, the exact picture's tail) never counts as a rest by itself.
  drawFrame() {
    const tab = this.tab;
    tab.dirty = false;
    if (!tab.picture) return;
    const moving = tab.moves !== this.movesDrawn && !this.stopped;
    this.movesDrawn = tab.moves;
    const n = tab.cloud.count, gl = tab.scene.gl;
    // What a moving frame costs the GPU, as the window measures its frames: reading one pixel
    // back waits for the drawing; the read before it waits out earlier work (the last frame,
    // the exact picture's tail), so only this frame's drawing is timed. Each read stalls the
    // browser's pipeline, so one moving frame in kMeasureEvery is timed.
    this.movingFrames = moving && this.wasMoving ? this.movingFrames + 1 : 0;
    const timed = moving && this.movingFrames % kMeasureEvery === 1;
    if (timed) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, onePixel);
    const t0 = performance.now();
    const drawn = tab.scene.draw(tab.picture, tab.view, moving ? tab.movingBudget : null);
    tab.drawnExact = !moving;
    let ms = null;
    if (timed) {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, onePixel);
      ms = performance.now() - t0;
      // The browser's compositor shares the (software) GPU and lands in some of these timings:
      // the least of the last three is the drawing's own cost.
      this.recentMs = [...this.recentMs.slice(-2), ms];
      tab.movingBudget = nextPointBudget(tab.movingBudget, n, Math.min(...this.recentMs),
                                         { ...kPageBudgetLimits, max: n });
    }
    this.wasMoving = moving;
    tab.stats.frames.push({ at: t0, ms, moving, points: drawn });
    if (tab.stats.frames.length > 600) tab.stats.frames.shift();
    // Only a changed text touches the page: any change repaints the panel, which software
    // compositing pays for in every following frame.
    const text = drawn < n ? `${drawn.toLocaleString()} of ${n.toLocaleString()} points (moving)`
                           : `${n.toLocaleString()} points`;
    if (this.statsElement.textContent !== text) this.statsElement.textContent = text;
    if (moving) this.restLater();
    else this.atRest();
  }

  atRest() {
    this.recentMs = [];
    const scene = this.tab.scene;
    // The moving subsets once the exact picture is on the screen (building them competes with
    // a software GPU for the CPU), before a drag needs them (or it builds them at once).
    if (scene.pending) setTimeout(() => scene.prepareSubsets(), kSubsetsAfterMs);
    if (!this.warming) {
      this.warming = true;  // then the programs the first picture did not need, one per task
      const next = () => { if (scene.warmUp()) setTimeout(next, 20); };
      setTimeout(next, kSubsetsAfterMs);
    }
    this.onRest();
  }

  // The exact picture once the camera has not moved for kRestMs (the wheel has no release).
  restLater() {
    clearTimeout(this.restTimer);
    const wait = kRestMs - (performance.now() - this.lastMove);
    this.restTimer = setTimeout(
      () => (performance.now() - this.lastMove >= kRestMs ? this.drawExactNow() : this.restLater()),
      Math.max(1, wait));
  }
}
