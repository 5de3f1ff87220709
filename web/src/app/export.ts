// Files with provenance: each export carries its parameters, the link that reproduces it, the
// engine version and the paper's citation.

import { csvFormatRows } from 'd3-dsv';
import { SERIES } from '../shared/protocol';
import type { CoreParams } from '../state/schema';
import type { TrajectoryBuffer } from '../trajectory/buffer';

export const CITATION = 'Y. Zheng and H. Löwen, Rototaxis: localization of active motion under rotation, Phys. Rev. Research 2, 023079 (2020)';

export interface Provenance {
  citation: string;
  link: string;
  engine: string;
  params: CoreParams;
  [extra: string]: unknown;
}

/** The parameters a run does not read, as the CLI's `unused` names them (contract.rs): γ in the
 *  overdamped model, which sees only κ0 and v0; the seed where there is no noise. */
export function unusedParams(model: 'inertial' | 'overdamped', p: CoreParams): string[] {
  const unused: string[] = [];
  if (model === 'overdamped') unused.push('gamma');
  if (p.noise_t === 0 && p.noise_r === 0) unused.push('seed');
  return unused;
}

export function download(blob: Blob, name: string): void {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

/** `# key: value` header lines for a CSV file. */
export function csvHeader(p: Provenance): string[] {
  return Object.entries(p).map(([k, v]) => `# ${k}: ${typeof v === 'string' ? v : JSON.stringify(v)}`);
}

/** The comparison B (`cmp=`) of a trajectory export: what made it, and its samples. */
export interface ComparisonRun {
  /** B's model, parameters, initial condition and T, under the first run's key names */
  made: Record<string, unknown>;
  buffer: TrajectoryBuffer;
}

function seriesOf(b: TrajectoryBuffer): Record<string, number[]> {
  const series: Record<string, number[]> = {};
  for (const name of SERIES) series[name] = Array.from(b.column(name));
  return series;
}

/** The run as JSON; with a comparison, B's series beside it under `comparison`, with B's inputs. */
export function trajectoryJson(p: Provenance, b: TrajectoryBuffer, cmp: ComparisonRun | null = null): string {
  const comparison = cmp ? { comparison: { ...cmp.made, decimation: cmp.buffer.decimation, series: seriesOf(cmp.buffer) } } : {};
  return JSON.stringify({ ...p, decimation: b.decimation, series: seriesOf(b), ...comparison });
}

/** The run as CSV; with a comparison, B's columns (`B_t`, `B_x`, …) beside the first run's and B's
 *  inputs in a `# comparison:` line (a run that stopped earlier leaves its cells empty). */
export function trajectoryCsv(p: Provenance, b: TrajectoryBuffer, cmp: ComparisonRun | null = null): string {
  const header = csvHeader({ ...p, decimation: b.decimation });
  if (!cmp) return `${header.join('\n')}\n${trajectoryRows(b)}`;
  header.push(`# comparison: ${JSON.stringify({ ...cmp.made, decimation: cmp.buffer.decimation })}`);
  const [a, c] = [SERIES.map((n) => b.column(n)), SERIES.map((n) => cmp.buffer.column(n))];
  const rows: string[][] = [[...SERIES, ...SERIES.map((n) => `B_${n}`)]];
  for (let i = 0; i < Math.max(b.length, cmp.buffer.length); i++) {
    const cell = (col: Float64Array, n: number) => (i < n ? String(col[i]) : '');
    rows.push([...a.map((col) => cell(col, b.length)), ...c.map((col) => cell(col, cmp.buffer.length))]);
  }
  return `${header.join('\n')}\n${csvFormatRows(rows)}\n`;
}

/** The samples, a column per series: what `rototaxis trajectory --format csv` prints for the
 *  same inputs, byte for byte (when no sample was dropped, decimation 1). */
export function trajectoryRows(b: TrajectoryBuffer): string {
  const cols = SERIES.map((n) => b.column(n));
  const rows: string[][] = [[...SERIES]];
  for (let i = 0; i < b.length; i++) rows.push(cols.map((c) => String(c[i])));
  return `${csvFormatRows(rows)}\n`;
}
