// The built-in lecture sequence: seven scenes that tell the paper's story, as data. A scene is a
// published state (a link's query: physics and view fields; the display fields stay as they
// are), the trajectory blocks it shows, and its card: a title, one to three plain sentences, the
// one equation it is about (by its number in the published paper) and one "try this".
//
// Numbers in the card's text are never written here: `{R*}`, `{kappa0}`, `{b}`, `{m*}` and
// `{m*hi}` are filled from the core (app/sequence.ts), `{m}`, `{gr}`, … (any field key) from the
// current state, and `{try:m}` … from `tryQuery`, which is what the card's "Do it" button sets.

/** The blocks of the trajectory view a scene may show; the phase diagram and the analysis views
 *  follow their own switches in the scene's query (map, portrait, stab, acc). */
export const SCENE_BLOCKS = ['frames', 'series', 'theory'] as const;
export type SceneBlock = (typeof SCENE_BLOCKS)[number];

/** The time-series panels (views/timeseries.ts): φ and θ; φ̇ and θ̇; τ; R, Ṙ and v². */
export const SERIES_PANELS = ['angles', 'rates', 'torque', 'radial'] as const;
export type SeriesPanel = (typeof SERIES_PANELS)[number];
/** A scene that names none shows Fig. 3c and 3e: the phases and the torque. On a slide two panels
 *  side by side are each a quarter of the screen high; four would be too small to read. */
export const DEFAULT_SCENE_SERIES: readonly SeriesPanel[] = ['angles', 'torque'];

export interface Scene {
  title: string;
  text: string;
  /** the text while no circle is stable at the current parameters, for a card whose `text`
   *  names the circle the swimmer locks onto: a card says only what holds for what is shown */
  unlocked?: string;
  equation: string;
  tryThis: string;
  /** fields the "Do it" button sets, as a query ("Dr=0"); empty: no button */
  tryQuery: string;
  /** the state: a link's query (physics and view fields) */
  query: string;
  show: SceneBlock[];
  /** the time-series panels it shows, at most two (none named: DEFAULT_SCENE_SERIES) */
  series?: SeriesPanel[];
}

/** A scene's query: the switches of the views it shows on, every other view off (a scene shows
 *  only the views it needs), then the rest of its state. */
function only(views: readonly ('map' | 'portrait' | 'stab' | 'acc')[], rest: string): string {
  const switches = (['map', 'portrait', 'stab', 'acc'] as const).map((v) => `${v}=${views.includes(v) ? 1 : 0}`);
  return `${switches.join('&')}&${rest}`;
}

const OVERDAMPED = 'model=overdamped&pu=0&m=2&g=1&gr=1&v0=1&mu=1&w=1&l=1';
const FIG5 = 'm=0.15&g=0.5&gr=0.25&R0=2.5&th0=0&ph0=pi/4';

export const SCENES: readonly Scene[] = [
  {
    title: 'The swimmer and the rototactic torque',
    text: 'A dumbbell of two unequal beads swims at speed v0 through a fluid that rotates at ω. The centrifugal force pulls harder on the heavier bead and turns the swimmer, with a torque that vanishes when it swims along the radius.',
    equation: 'eqs. (3)–(4): τ = −(m/2) μ̃ l ω² R sin(θ − φ)',
    tryThis: 'Aim the swimmer straight out along the radius (φ_int = θ_int = {try:ph0}): the torque in the time series starts at zero.',
    tryQuery: 'ph0=0',
    query: only([], `${FIG5}&T=60`),
    show: ['frames', 'series'],
    series: ['torque', 'angles'],
  },
  {
    title: 'Overdamped: rosettes about R*',
    text: 'Without inertia the distance R and the angle α = θ − φ go round a closed orbit about the fixed point R* = {R*}. In the rest frame that orbit is a rosette: the swimmer never leaves the centre. Each orbit is one level line of the invariant.',
    equation: 'eq. (12): I = R sin α e^(−κ0R²/(2v0)), κ0 = {kappa0}',
    tryThis: 'Start the swimmer farther out, at R_int = {try:R0}: a larger rosette, still closed.',
    tryQuery: 'R0=8',
    query: only(['portrait'], `${OVERDAMPED}&R0=5&th0=pi/4&ph0=0&T=60`),
    show: ['frames'],
  },
  {
    title: 'Any noise localizes the overdamped swimmer',
    text: 'Only the lines α = 0 and α = ±π lead out to infinity, and they are unstable: a small deviation grows like e^(κ0R²/(2v0)). With rotational noise D_r = {Dr} the swimmer is turned back almost at once and circles R* = {R*}.',
    equation: 'eq. (11): α̇ = (κ0R − v0/R) sin α',
    tryThis: 'Switch the noise off (D_r = {try:Dr}): the swimmer runs much farther out along the line before the round-off of the integrator turns it back.',
    tryQuery: 'Dr=0',
    query: only([], `${OVERDAMPED}&R0=1.5&th0=0&ph0=0&Dr=0.01&T=60`),
    show: ['frames', 'series'],
    series: ['radial', 'torque'],
  },
  {
    title: 'With inertia: lock on or escape',
    text: 'Give the swimmer a mass m. Above m* = {m*} it locks onto a circle of radius b = {b}: the phases lock and the torque becomes constant. Lighter swimmers stay on epicycles.',
    unlocked:
      'At m = {m} no circle is stable (the circle is stable from m* = {m*} on): the phases do not lock and the torque keeps oscillating, so the swimmer stays on epicycles or escapes.',
    equation: 'eq. (22): b = γv0 / √(m²ω0⁴ + γ²(ω − ω0)²)',
    tryThis: 'Make the swimmer lighter, m = {try:m} (below m*): the circle is unstable and the orbit stays epicyclic, as in Fig. 5 left.',
    tryQuery: 'm=0.05',
    query: only([], `${FIG5}&T=200`),
    show: ['frames', 'series'],
    series: ['rates', 'torque'],
  },
  {
    title: 'Spiral basins: which starts stay confined',
    text: 'Each cell is one initial condition (φ_int, R_int): blue stays confined, yellow escapes past the cut-off R = {cut} by T = {mapT}. The domain walls spiral, and the confined domain grows as m falls.',
    equation: 'eqs. (1)–(2), classified at time T',
    tryThis: 'Make the swimmer heavier, m = {try:m}: the main map loses most of its blue.',
    tryQuery: 'm=0.4',
    query: only(['map'], 'm=0.2&g=0.5&gr=0.2&mu=1&tomo=0.08,0.1,0.15,0.2,0.25,0.4'),
    show: [],
  },
  {
    title: 'The circle is stable between two masses m*',
    text: 'Linearising about the circle gives six eigenvalues λ. The circle is stable while Re λ* < 0: from m* = {m*} up to m* = {m*hi}, for γ_R = {gr}.',
    equation: 'eq. (23), with Re λ*(m*) = 0 (eq. 24)',
    tryThis: 'Raise the rotational friction to γ_R = {try:gr}: both transitions m* move.',
    tryQuery: 'gr=0.5',
    query: only(['stab'], `${FIG5}&T=200&smin=0.02&smax=1&sn=60&play=0`),
    show: [],
  },
  {
    title: 'How good is the linear theory?',
    text: 'Near the fixed point R* = {R*} the linear theory predicts the epicycle amplitude. The map shows how far it is from the full overdamped equations over initial deviations of ±{accx}; the black contour, where there is one, marks 5 %.',
    equation: 'eq. (17): δR̃max = √(v0δα0²/(2κ0) + δR0²)',
    tryThis: 'Widen the box to ±{try:accx}: the agreement is lost far from the fixed point.',
    tryQuery: 'accx=0.3',
    query: only(['acc'], 'model=overdamped&pu=0&m=1&mu=1&gr=2&v0=1&g=1&w=1&l=1&R0=2.2&th0=pi/2&ph0=0&T=60'),
    show: [],
  },
];
