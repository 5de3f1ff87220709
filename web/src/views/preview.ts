// On a phone the frames are far above the map: a tap on a cell draws its trajectory right under
// the map, small, in the rest frame (the start in green, the path in the page's colour, where it
// ends in red), so the answer appears where the person is looking.

import type { TrajectoryBuffer } from '../trajectory/buffer';

export class TrajectoryPreview {
  readonly root: HTMLElement;
  private canvas: HTMLCanvasElement;
  private caption: HTMLElement;

  constructor(container: HTMLElement) {
    this.root = document.createElement('figure');
    this.root.className = 'trajectory-preview';
    this.root.hidden = true;
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('role', 'img');
    this.caption = document.createElement('figcaption');
    this.root.append(this.canvas, this.caption);
    container.appendChild(this.root);
  }

  /** Show the trajectory from the picked cell (after a pick: until then it is hidden). */
  show(): void {
    this.root.hidden = false;
  }

  draw(buffer: TrajectoryBuffer, r0: number, escaped: boolean): void {
    if (this.root.hidden) return;
    const size = this.root.clientWidth;
    if (size <= 0) return;
    const dpr = window.devicePixelRatio || 1;
    this.canvas.width = Math.round(size * dpr);
    this.canvas.height = Math.round(size * dpr);
    this.canvas.style.height = `${size}px`;
    const ctx = this.canvas.getContext('2d')!;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, size, size);
    const xs = buffer.column('x');
    const ys = buffer.column('y');
    const n = buffer.length;
    let extent = 1;
    for (let i = 0; i < n; i++) extent = Math.max(extent, Math.abs(xs[i]), Math.abs(ys[i]));
    const k = (size / 2 - 6) / extent;
    const px = (x: number) => size / 2 + k * x;
    const py = (y: number) => size / 2 - k * y;
    const style = getComputedStyle(document.documentElement);
    ctx.strokeStyle = style.getPropertyValue('--path').trim() || '#1f4e9c';
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    for (let i = 0; i < n; i++) (i === 0 ? ctx.moveTo : ctx.lineTo).call(ctx, px(xs[i]), py(ys[i]));
    ctx.stroke();
    const dot = (x: number, y: number, colour: string) => {
      ctx.fillStyle = colour;
      ctx.beginPath();
      ctx.arc(px(x), py(y), 4, 0, 2 * Math.PI);
      ctx.fill();
    };
    if (n > 0) {
      dot(xs[0], ys[0], style.getPropertyValue('--initial').trim() || '#1a9b3c');
      dot(xs[n - 1], ys[n - 1], style.getPropertyValue('--current').trim() || '#d0312d');
    }
    const fate = escaped ? 'escapes' : 'stays confined';
    this.caption.textContent = `From R_int = ${Number(r0.toPrecision(4))}: the swimmer ${fate} (rest frame, to scale ±${Number(extent.toPrecision(2))} l). The frames above show it in full.`;
    this.canvas.setAttribute('aria-label', `trajectory from the picked cell: it ${fate}`);
    this.root.dataset.points = String(n);
  }
}
