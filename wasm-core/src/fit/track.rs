//! A measured track: samples (t, x, y) in the lab (rest) frame, in the paper's units, and
//! optionally φ, the swimmer's orientation. Read from comma-separated text with a header row;
//! lines that start with `#` (the '# key: value' lines of the page's and the CLI's CSVs) and
//! blank lines are skipped, other columns are ignored and named.

/// The samples of one track, t strictly increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub t: Vec<f64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub phi: Option<Vec<f64>>,
    /// the header's other columns, which the fit does not read
    pub ignored: Vec<String>,
}

impl Track {
    pub fn len(&self) -> usize {
        self.t.len()
    }

    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The measured values: x and y per sample, and φ where given.
    pub fn observations(&self) -> usize {
        self.len() * if self.phi.is_some() { 3 } else { 2 }
    }
}

/// Read a track. An error names the row (counted from 1, the header included) and the problem.
pub fn parse_csv(text: &str) -> Result<Track, String> {
    let mut rows = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((header_row, header)) = rows.next() else {
        return Err("the file is empty: it needs a header row naming the columns t, x, y (and optionally phi)".into());
    };
    let names: Vec<String> = header.split(',').map(|s| s.trim().trim_matches('"').to_string()).collect();
    let column = |name: &str| names.iter().position(|n| n == name);
    let mut at = [0usize; 3];
    for (k, name) in ["t", "x", "y"].iter().enumerate() {
        at[k] = column(name).ok_or_else(|| {
            format!("row {} (the header): no column {name}; the header names {}", header_row + 1, names.join(", "))
        })?;
    }
    let phi_at = column("phi");
    let ignored = names.iter().filter(|n| !["t", "x", "y", "phi"].contains(&n.as_str())).cloned().collect();
    let mut track = Track { t: vec![], x: vec![], y: vec![], phi: phi_at.map(|_| vec![]), ignored };
    for (i, line) in rows {
        let row = i + 1;
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        let value = |name: &str, k: usize| -> Result<f64, String> {
            let cell = cells.get(k).ok_or_else(|| {
                format!(
                    "row {row}: no value of {name} (the row has {} of the header's {} columns)",
                    cells.len(),
                    names.len()
                )
            })?;
            match cell.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(format!("row {row}: {name} is not a number: '{cell}'")),
            }
        };
        let t = value("t", at[0])?;
        if let Some(&last) = track.t.last() {
            if t <= last {
                return Err(format!("row {row}: t = {t} does not increase (the row before has t = {last})"));
            }
        }
        track.t.push(t);
        track.x.push(value("x", at[1])?);
        track.y.push(value("y", at[2])?);
        if let (Some(k), Some(phi)) = (phi_at, track.phi.as_mut()) {
            phi.push(value("phi", k)?);
        }
    }
    if track.is_empty() {
        return Err(format!("the file has a header (row {}) and no samples", header_row + 1));
    }
    Ok(track)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_the_columns_it_needs_and_names_the_others() {
        let t = parse_csv("# paper: x\nt,x,y,vx,phi\n0,1,2,9,0.5\n0.1,1.5,2.5,9,0.6\n").unwrap();
        assert_eq!(t.t, vec![0.0, 0.1]);
        assert_eq!(t.y, vec![2.0, 2.5]);
        assert_eq!(t.phi, Some(vec![0.5, 0.6]));
        assert_eq!(t.ignored, vec!["vx".to_string()]);
        assert_eq!(t.observations(), 6);
    }

    #[test]
    fn names_the_row_and_the_problem() {
        let cases = [
            ("", "the file is empty"),
            ("t,x\n0,1\n", "row 1 (the header): no column y"),
            ("t,x,y\n0,1,abc\n", "row 2: y is not a number: 'abc'"),
            ("t,x,y\n0,1,2\n0,1,2\n", "row 3: t = 0 does not increase"),
            ("t,x,y\n0,1,2\n1,1\n", "row 3: no value of y"),
            ("t,x,y\n0,1,NaN\n", "row 2: y is not a number: 'NaN'"),
            ("t,x,y\n", "no samples"),
        ];
        for (text, want) in cases {
            let e = parse_csv(text).unwrap_err();
            assert!(e.contains(want), "{text:?}: {e}");
        }
    }
}
