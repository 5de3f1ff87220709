// A short video (WebM, MediaRecorder) of the animation in the rest and rotating frames, where the
// browser supports it: the frames are composed onto one canvas as the animation plays.

import { figureSvg } from './snapshot';

export function videoSupported(): boolean {
  return typeof MediaRecorder !== 'undefined' && typeof HTMLCanvasElement.prototype.captureStream === 'function' && MediaRecorder.isTypeSupported('video/webm');
}

/** Record `figures` side by side until `finished()` says so (or `maxSeconds` pass). */
export async function recordVideo(figures: HTMLElement[], finished: () => boolean, maxSeconds: number): Promise<Blob> {
  const sizes = figures.map((f) => f.getBoundingClientRect());
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(sizes.reduce((w, r) => w + r.width, 0));
  canvas.height = Math.round(Math.max(...sizes.map((r) => r.height)));
  const ctx = canvas.getContext('2d')!;
  const stream = canvas.captureStream(30);
  const type = MediaRecorder.isTypeSupported('video/webm;codecs=vp9') ? 'video/webm;codecs=vp9' : 'video/webm';
  const recorder = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: 4_000_000 });
  const chunks: Blob[] = [];
  recorder.ondataavailable = (e) => e.data.size > 0 && chunks.push(e.data);
  const stopped = new Promise<void>((resolve) => (recorder.onstop = () => resolve()));
  recorder.start(250);
  const start = performance.now();
  const drawOnce = () =>
    Promise.all(
      figures.map(
        (f) =>
          new Promise<HTMLImageElement>((resolve) => {
            const img = new Image();
            img.onload = () => resolve(img);
            img.onerror = () => resolve(img);
            img.src = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(figureSvg(f))}`;
          }),
      ),
    ).then((imgs) => {
      let x = 0;
      imgs.forEach((img, k) => {
        if (img.width > 0) ctx.drawImage(img, x, 0, sizes[k].width, sizes[k].height);
        x += sizes[k].width;
      });
    });
  // keep drawing until the animation ends, and for at least MIN_SECONDS: the stream takes a frame
  // only when the canvas changes, and a run that ended at once left the recorder with no frame
  // and the download empty
  let frames = 0;
  do {
    await drawOnce();
    frames++;
    await new Promise((r) => requestAnimationFrame(r));
  } while ((!finished() || performance.now() - start < MIN_SECONDS * 1000 || frames < 3) && performance.now() - start < maxSeconds * 1000);
  await drawOnce();
  recorder.requestData();
  recorder.stop();
  await stopped;
  if (chunks.length === 0) throw new Error('the browser recorded no frame');
  return new Blob(chunks, { type: 'video/webm' });
}

/** The shortest video, in seconds: a few of the recorder's 250 ms slices. */
const MIN_SECONDS = 0.6;
