// The first visit: one line on what the page shows and what to try first, and a legend of every
// symbol in the frames. It shows once (remembered in localStorage), never in presentation mode,
// an embed or a lecture scene; the help dialog (`?`) always holds the same legend.

const REMEMBER = 'rototaxis.welcomed';

export const FIRST_LINE =
  'A swimmer in a rotating fluid, shown in the rest frame and the rotating frame. Drag its green ring to start it elsewhere, or pick a figure of the paper.';

const NS = 'http://www.w3.org/2000/svg';

function icon(draw: (svg: SVGSVGElement) => void): SVGSVGElement {
  const svg = document.createElementNS(NS, 'svg');
  svg.setAttribute('viewBox', '0 0 40 24');
  svg.setAttribute('width', '40');
  svg.setAttribute('height', '24');
  svg.setAttribute('aria-hidden', 'true');
  draw(svg);
  return svg;
}

function shape(svg: SVGSVGElement, tag: string, attrs: Record<string, string | number>): void {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  svg.appendChild(e);
}

/** Every symbol of the frames, drawn as the frames draw it, with what it means. */
const SYMBOLS: readonly [(svg: SVGSVGElement) => void, string][] = [
  [(s) => shape(s, 'circle', { cx: 20, cy: 12, r: 7, class: 'marker-initial' }), 'where the swimmer starts: drag it to start it elsewhere'],
  [
    (s) => {
      shape(s, 'line', { x1: 6, y1: 12, x2: 28, y2: 12, style: 'stroke: var(--initial); stroke-width: 2; stroke-dasharray: 3 3' });
      shape(s, 'circle', { cx: 30, cy: 12, r: 6, class: 'aim-handle' });
    },
    'the direction it starts swimming in: drag the handle to aim it',
  ],
  [
    (s) => {
      shape(s, 'line', { x1: 10, y1: 12, x2: 30, y2: 12, style: 'stroke: var(--heavy); stroke-width: 2.5' });
      shape(s, 'circle', { cx: 10, cy: 12, r: 6, style: 'fill: var(--heavy)' });
      shape(s, 'circle', { cx: 30, cy: 12, r: 4, style: 'fill: var(--light); stroke: var(--heavy); stroke-width: 1.5' });
    },
    'the dumbbell now: the heavy bead (black) and the light one (white)',
  ],
  [(s) => shape(s, 'circle', { cx: 20, cy: 12, r: 7, class: 'marker-current' }), 'the swimmer’s centre now; the red arrow is where it swims'],
  [(s) => shape(s, 'path', { d: 'M4 18 Q20 0 36 14', style: 'fill: none; stroke: var(--path); stroke-width: 2.5' }), 'the path so far'],
  [(s) => shape(s, 'path', { d: 'M4 18 Q20 0 36 14', style: 'fill: none; stroke: var(--path-future); stroke-width: 2' }), 'the path still to come'],
  [
    (s) => shape(s, 'line', { x1: 4, y1: 12, x2: 36, y2: 12, style: 'stroke: #e08a00; stroke-width: 2; stroke-dasharray: 6 5' }),
    'a predicted circle the swimmer can settle on: R* (overdamped) or b of its branch (A, B−, B+)',
  ],
  [
    (s) => shape(s, 'line', { x1: 4, y1: 12, x2: 36, y2: 12, style: 'stroke: #b9a27a; stroke-width: 1.5; stroke-dasharray: 2 4' }),
    'a predicted circle that is unstable: the swimmer leaves it',
  ],
];

/** The legend of the frames' symbols. */
export function symbolLegend(): HTMLElement {
  const dl = document.createElement('dl');
  dl.className = 'symbol-legend';
  for (const [draw, meaning] of SYMBOLS) {
    const dt = document.createElement('dt');
    dt.appendChild(icon(draw));
    const dd = document.createElement('dd');
    dd.textContent = meaning;
    dl.append(dt, dd);
  }
  return dl;
}

/** The first-visit line over the top of the frames, with the legend folded, unless it was closed
 *  before or the page is on show. It lies over the frames rather than above them, so that it
 *  moves nothing when it appears (no layout shift) and the swimmer stays on the first screen. */
export function showWelcome(frames: HTMLElement, quiet: boolean): void {
  let seen = false;
  try {
    seen = localStorage.getItem(REMEMBER) === '1';
  } catch {
    // storage refused (a private window, file://): the card shows, and closes for this visit
  }
  if (seen || quiet) return;
  const card = document.createElement('section');
  card.id = 'welcome';
  card.className = 'welcome';
  card.setAttribute('aria-label', 'What this page shows');
  const line = document.createElement('p');
  line.className = 'welcome-line';
  line.textContent = FIRST_LINE;
  // the legend one tap away: the first screen keeps the swimmer in view
  const legend = document.createElement('details');
  legend.className = 'welcome-legend';
  const title = document.createElement('summary');
  title.textContent = 'What the frames show';
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'welcome-close';
  close.textContent = 'Got it';
  close.addEventListener('click', () => {
    try {
      localStorage.setItem(REMEMBER, '1');
    } catch {}
    card.remove();
  });
  const note = document.createElement('p');
  note.className = 'welcome-note';
  note.textContent = 'The legend stays in the help: press ? or the ? button.';
  legend.append(title, symbolLegend(), note);
  card.append(line, legend, close);
  frames.prepend(card);
}
