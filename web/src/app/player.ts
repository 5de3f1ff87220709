// The animation clock: simulated time advances by `speed` per second of real time, never past
// what the worker has computed. Independent of the integration step.

export class Player {
  time = 0;
  playing = false;
  speed = 1;
  private last = 0;
  private frames = 0;
  private fpsStart = 0;
  fps = 0;

  constructor(
    private readonly available: () => number,
    private readonly end: () => number,
    private readonly onFrame: (t: number) => void,
    private readonly onState: (playing: boolean) => void,
  ) {
    requestAnimationFrame((now) => this.tick(now));
  }

  private tick(now: number): void {
    const dt = this.last ? Math.min(0.1, (now - this.last) / 1000) : 0;
    this.last = now;
    if (this.playing) {
      this.frames++;
      if (now - this.fpsStart >= 1000) {
        this.fps = (this.frames * 1000) / (now - this.fpsStart);
        this.frames = 0;
        this.fpsStart = now;
      }
      const limit = Math.min(this.available(), this.end());
      this.time = Math.min(this.time + this.speed * dt, limit);
      this.onFrame(this.time);
      if (this.time >= this.end()) this.pause();
    } else {
      this.frames = 0;
      this.fpsStart = now;
    }
    requestAnimationFrame((t) => this.tick(t));
  }

  play(): void {
    if (this.time >= this.end()) this.time = 0;
    this.playing = true;
    this.onState(true);
  }

  pause(): void {
    this.playing = false;
    this.onState(false);
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  seek(t: number): void {
    this.time = Math.max(0, Math.min(t, this.available(), this.end()));
    this.onFrame(this.time);
  }

  reset(): void {
    this.seek(0);
  }

  /** One step of `dt` of simulated time, paused. */
  step(dt: number): void {
    this.pause();
    this.seek(this.time + dt);
  }
}
