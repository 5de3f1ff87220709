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

export function trajectoryJson(p: Provenance, b: TrajectoryBuffer): string {
  const series: Record<string, number[]> = {};
  for (const name of SERIES) series[name] = Array.from(b.column(name));
  return JSON.stringify({ ...p, decimation: b.decimation, series });
}

export function trajectoryCsv(p: Provenance, b: TrajectoryBuffer): string {
  return `${csvHeader({ ...p, decimation: b.decimation }).join('\n')}\n${trajectoryRows(b)}`;
}

/** The samples, a column per series: what `rototaxis trajectory --format csv` prints for the
 *  same inputs, byte for byte (when no sample was dropped, decimation 1). */
export function trajectoryRows(b: TrajectoryBuffer): string {
  const cols = SERIES.map((n) => b.column(n));
  const rows: string[][] = [[...SERIES]];
  for (let i = 0; i < b.length; i++) rows.push(cols.map((c) => String(c[i])));
  return `${csvFormatRows(rows)}\n`;
}
