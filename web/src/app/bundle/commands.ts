// The command lines of the CLI (`rototaxis`, wasm-core/src/bin) that regenerate a figure
// bundle's CSV files byte for byte: every input the page used, written out as a flag, so a
// command does not depend on the CLI's defaults. Numbers are written as String(x) writes them,
// which Rust reads back as the same double.

import type { ClassifySettings, Grid, Initial, ModelKind, Params } from '../../shared/core-types.generated';
import type { TrajectorySettings } from '../../shared/protocol';

/** A flag and its value; a value with a space or a shell character is quoted. */
function flag(name: string, value: string | number): string {
  const v = String(value);
  return `--${name} ${/^[\w.+\-/,:]+$/.test(v) ? v : `'${v.replace(/'/g, `'\\''`)}'`}`;
}

export function modelFlags(model: ModelKind): string[] {
  return [flag('model', model)];
}

/** Every parameter, v0 included (so paper units do not matter), noise only when present. */
export function paramFlags(p: Params): string[] {
  const out = [flag('m', p.m), flag('mu', p.mu), flag('l', p.l), flag('gamma', p.gamma), flag('gamma-r', p.gamma_r), flag('v0', p.v0), flag('omega', p.omega)];
  if (p.torque_m !== 0) out.push(flag('torque-m', p.torque_m));
  if (p.noise_t !== 0 || p.noise_r !== 0) out.push(flag('noise-t', p.noise_t), flag('noise-r', p.noise_r), flag('seed', p.seed));
  return out;
}

export function initialFlags(ic: Initial): string[] {
  return [flag('r0', ic.r0), flag('theta0', ic.theta0), flag('phi0', ic.phi0), flag('init-velocity', ic.init_velocity)];
}

/** `rototaxis trajectory`: the page's trajectory (engine/client.ts trajectorySettings). */
export function trajectoryCommand(p: Params, ic: Initial, s: TrajectorySettings): string {
  const method =
    s.method.kind === 'dopri5'
      ? [flag('method', 'dopri5'), flag('rtol', s.method.rtol), flag('atol', s.method.atol), flag('dt-max', s.method.dt_max)]
      : [flag('method', 'rk4'), flag('dt', s.method.dt)];
  const stop = s.r_stop === null || s.r_stop === undefined ? [] : [flag('r-stop', s.r_stop)];
  return [
    'rototaxis trajectory',
    ...modelFlags(s.model),
    ...paramFlags(p),
    ...initialFlags(ic),
    flag('t', s.t_end),
    flag('samples', s.samples),
    ...method,
    ...stop,
    '--format csv',
  ].join(' ');
}

function earlyName(e: ClassifySettings['early']): string {
  if (e.escape && e.settle) return 'all';
  if (e.escape) return 'escape';
  return e.settle ? 'settle' : 'off';
}

/** `rototaxis phase-diagram`: a map of initial conditions (the page's MapInputs). */
export function phaseDiagramCommand(p: Params, g: Grid, s: ClassifySettings): string {
  // the map's own method: the fixed-step ones (etdrk4, rk4, auto) with the accuracy step asked
  // for, or none: the core's default for the map's noise, as the page asks
  const dt = s.dt === null ? [] : [flag('dt', s.dt)];
  const method = s.method === 'dopri5' ? [flag('method', 'dopri5'), flag('rtol', s.rtol)] : [flag('method', s.method), ...dt];
  return [
    'rototaxis phase-diagram',
    ...modelFlags(s.model),
    ...paramFlags(p),
    flag('nx', g.nx),
    flag('ny', g.ny),
    flag('phi-min', g.phi_min),
    flag('phi-max', g.phi_max),
    flag('r-min', g.r_min),
    flag('r-max', g.r_max),
    flag('theta0', g.theta0),
    flag('init-velocity', g.init_velocity),
    flag('t', s.t_end),
    flag('cutoff', s.cutoff),
    ...method,
    flag('early', earlyName(s.early)),
    ...(s.refine > 1 ? [flag('refine', s.refine)] : []),
    '--threads 4 --format csv',
  ].join(' ');
}

/** `rototaxis stability-curve`: the Fig. 6 sweep at the page's masses. */
export function stabilityCurveCommand(model: ModelKind, p: Params, ic: Initial, masses: readonly number[], tEnd: number): string {
  return [
    'rototaxis stability-curve',
    ...modelFlags(model),
    ...paramFlags(p),
    ...initialFlags(ic),
    flag('m-list', masses.join(',')),
    flag('t', tEnd),
    '--format csv',
  ].join(' ');
}

/** `rototaxis accuracy-map`: the Fig. 7 map. */
export function accuracyMapCommand(p: Params, n: number, half: number, periods: number): string {
  return ['rototaxis accuracy-map', ...paramFlags(p), flag('nx', n), flag('ny', n), flag('box', half), flag('periods', periods), '--format csv'].join(' ');
}

/** `rototaxis portrait`: the Fig. 2 grid. */
export function portraitCommand(p: Params, ic: Initial, nr: number, na: number): string {
  return ['rototaxis portrait', ...paramFlags(p), ...initialFlags(ic), flag('nr', nr), flag('na', na), '--format csv'].join(' ');
}

/** Parts of a bundle's sharded commands: a small cluster's array job. */
export const SHARDS = 4;

/** The sharded form of a command that shards (`phase-diagram` without --refine, whose cells
 *  depend on their tiles, and `stability-curve`): its JSON in SHARDS parts, each part a job of
 *  an array, joined by `rototaxis merge` into the bytes the command prints without
 *  `--format csv`. Null for a command that does not shard. */
export function shardedCommand(command: string, file: string): string | null {
  if (!/^rototaxis (phase-diagram|stability-curve) /.test(command) || command.includes('--refine')) return null;
  return `for k in $(seq ${SHARDS}); do ${jsonCommand(command)} --shard $k/${SHARDS} > ${file}.part$k.json; done; rototaxis merge ${file}.part*.json`;
}

/** A command's JSON form: the command without `--format csv`. */
export function jsonCommand(command: string): string {
  return command.replace(/ --format csv$/, '');
}
