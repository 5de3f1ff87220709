// d3.contours works in grid units (x: columns, y: rows, row 0 at the bottom of our maps); this
// maps its geometry onto a plot area whose x and y ranges are given in pixels.

import * as d3 from 'd3';

export function gridPath(cols: number, rows: number, xRange: number[], yRange: number[]): d3.GeoPath {
  const sx = (xRange[1] - xRange[0]) / cols;
  const sy = (yRange[0] - yRange[1]) / rows;
  const x0 = xRange[0];
  const yb = yRange[0];
  return d3.geoPath(
    d3.geoTransform({
      point(px, py) {
        this.stream.point(x0 + px * sx, yb - py * sy);
      },
    }),
  );
}
