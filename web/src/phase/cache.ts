// Finished tiles by key (every input, the rectangle and the engine version), least recently used
// dropped first, so moving a slider back shows the earlier map at once.

import type { MapInputs, Rect, StepChoice } from '../shared/tiles';

export interface CachedTile {
  codes: Uint8Array;
  values: Float64Array;
  /** the core's cell centres: φ_int of each column, R_int of each row (Grid::phi, Grid::r) */
  phis: Float64Array;
  radii: Float64Array;
  /** the fixed step the map's cells take (a map or probability tile) */
  step?: StepChoice | null;
}

export class TileCache {
  private map = new Map<string, CachedTile>();
  private bytes = 0;

  constructor(private readonly maxBytes = 96 * 1024 * 1024) {}

  get(key: string): CachedTile | undefined {
    const t = this.map.get(key);
    if (t) {
      // refresh its place in the LRU order
      this.map.delete(key);
      this.map.set(key, t);
    }
    return t;
  }

  set(key: string, tile: CachedTile): void {
    if (this.map.has(key)) return;
    this.map.set(key, tile);
    this.bytes += tileBytes(tile);
    for (const [k, t] of this.map) {
      if (this.bytes <= this.maxBytes) break;
      this.map.delete(k);
      this.bytes -= tileBytes(t);
    }
  }

  /** The bytes the cache holds: the four arrays of every tile in it. */
  get byteCount(): number {
    return this.bytes;
  }

  get size(): number {
    return this.map.size;
  }
}

/** A tile's arrays, in bytes: what it adds to the cache and what its eviction gives back. */
function tileBytes(t: CachedTile): number {
  return t.codes.byteLength + t.values.byteLength + t.phis.byteLength + t.radii.byteLength;
}

/** Serialise with sorted keys, so equal inputs give equal keys whatever the property order. */
function canonical(v: unknown): string {
  if (Array.isArray(v)) return `[${v.map(canonical).join(',')}]`;
  if (v && typeof v === 'object') {
    return `{${Object.keys(v)
      .sort()
      .map((k) => `${JSON.stringify(k)}:${canonical((v as Record<string, unknown>)[k])}`)
      .join(',')}}`;
  }
  // numbers as their exact shortest form; -0 kept apart from 0
  if (typeof v === 'number' && Object.is(v, -0)) return '-0';
  return JSON.stringify(v);
}

export function inputsKey(engine: string, inputs: MapInputs): string {
  return `${engine}|${canonical(inputs)}`;
}

export function tileKey(engine: string, inputs: MapInputs, rect: Rect): string {
  return `${inputsKey(engine, inputs)}|${canonical(rect)}`;
}
