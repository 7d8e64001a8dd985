//! A uniform grid of cells at least one diameter wide, as intrusive doubly
//! linked lists, so that a disc's possible partners are in the 3 x 3 block
//! of cells around its own and moving a disc between cells is O(1).

/// Cell grid over `[0, lx) x [0, lz)`.
#[derive(Clone, Debug)]
pub struct CellList {
    /// Cells along x.
    pub nx: usize,
    /// Cells along z.
    pub nz: usize,
    /// Cell width along x.
    pub wx: f64,
    /// Cell width along z.
    pub wz: f64,
    /// Whether z wraps (periodic in both directions).
    pub periodic_z: bool,
    head: Vec<u32>,
    next: Vec<u32>,
    prev: Vec<u32>,
    /// The cell of each disc.
    pub cell_of: Vec<u32>,
    /// Coordinates `(cx, cz)` of each cell (no integer division in the hot loop).
    cell_coords: Vec<(u32, u32)>,
    /// The 3 x 3 block around each cell, 9 entries a cell in the order
    /// `(dz + 1) * 3 + (dx + 1)`, [`NONE`] past a wall.
    blocks: Vec<[u32; 9]>,
}

/// An empty link, or a block entry past a wall.
pub const NONE: u32 = u32::MAX;

/// For each face a disc crosses (0 = -x, 1 = +x, 2 = -z, 3 = +z), the
/// entries of the new cell's block that were not in the old cell's block:
/// the far row or column. With at least 4 cells a periodic side (see
/// [`CellList::new`]) they are always new cells.
pub const FACE_ROW: [[usize; 3]; 4] = [[0, 3, 6], [2, 5, 8], [0, 1, 2], [6, 7, 8]];

/// For each face, the block entry of the cell across it.
pub const FACE_STEP: [usize; 4] = [3, 5, 1, 7];

impl CellList {
    /// A grid of cells at least `diameter` wide, `min_width` wide where the
    /// box allows, and at least 4 a side in periodic directions: with 3 or
    /// fewer the 3 x 3 block spans the whole period, a pair is seen through
    /// one periodic image only, and a collision through the other is missed.
    /// Discs are added with [`CellList::insert`].
    ///
    /// # Panics
    /// If a periodic direction is shorter than 4 diameters (scenes are
    /// validated against this before an engine is built).
    pub fn new(
        lx: f64,
        lz: f64,
        diameter: f64,
        min_width: f64,
        periodic_z: bool,
        n_discs: usize,
    ) -> Self {
        let cells = |l: f64, periodic: bool| -> usize {
            let most = (l / diameter).floor() as usize;
            let wanted = (l / min_width.max(diameter)).floor() as usize;
            if periodic {
                assert!(
                    most >= 4,
                    "a periodic box side must be at least 4 diameters, got {l}"
                );
                wanted.max(4)
            } else {
                wanted.max(1)
            }
        };
        let nx = cells(lx, true);
        let nz = cells(lz, periodic_z);
        let mut grid = Self {
            nx,
            nz,
            wx: lx / nx as f64,
            wz: lz / nz as f64,
            periodic_z,
            head: vec![NONE; nx * nz],
            next: vec![NONE; n_discs],
            prev: vec![NONE; n_discs],
            cell_of: vec![NONE; n_discs],
            cell_coords: Vec::with_capacity(nx * nz),
            blocks: Vec::with_capacity(nx * nz),
        };
        for c in 0..nx * nz {
            let (cx, cz) = (c % nx, c / nx);
            grid.cell_coords.push((cx as u32, cz as u32));
            let mut block = [NONE; 9];
            for (k, entry) in block.iter_mut().enumerate() {
                let (dx, dz) = (k as isize % 3 - 1, k as isize / 3 - 1);
                if let Some(n) = grid.neighbour(cx, cz, dx, dz) {
                    *entry = n as u32;
                }
            }
            grid.blocks.push(block);
        }
        grid
    }

    /// The 3 x 3 block of cells around cell `c` (see [`FACE_ROW`]).
    #[inline]
    pub fn block(&self, c: usize) -> &[u32; 9] {
        &self.blocks[c]
    }

    /// The cell coordinates containing point `r` (clamped into the grid).
    pub fn coords_of(&self, r: [f64; 2]) -> (usize, usize) {
        let cx = ((r[0] / self.wx).floor().max(0.0) as usize).min(self.nx - 1);
        let cz = ((r[1] / self.wz).floor().max(0.0) as usize).min(self.nz - 1);
        (cx, cz)
    }

    /// Cell index of coordinates.
    #[inline]
    pub fn index(&self, cx: usize, cz: usize) -> usize {
        cz * self.nx + cx
    }

    /// Coordinates of a cell index.
    #[inline]
    pub fn coords(&self, c: usize) -> (usize, usize) {
        let (cx, cz) = self.cell_coords[c];
        (cx as usize, cz as usize)
    }

    /// Adds disc `i` to cell `c`.
    pub fn insert(&mut self, i: usize, c: usize) {
        let h = self.head[c];
        self.next[i] = h;
        self.prev[i] = NONE;
        if h != NONE {
            self.prev[h as usize] = i as u32;
        }
        self.head[c] = i as u32;
        self.cell_of[i] = c as u32;
    }

    /// Removes disc `i` from its cell.
    pub fn remove(&mut self, i: usize) {
        let (p, n) = (self.prev[i], self.next[i]);
        if p != NONE {
            self.next[p as usize] = n;
        } else {
            self.head[self.cell_of[i] as usize] = n;
        }
        if n != NONE {
            self.prev[n as usize] = p;
        }
        self.cell_of[i] = NONE;
    }

    /// Moves disc `i` to cell `c`.
    pub fn relocate(&mut self, i: usize, c: usize) {
        self.remove(i);
        self.insert(i, c);
    }

    /// Empties every cell.
    pub fn clear(&mut self) {
        self.head.fill(NONE);
        self.cell_of.fill(NONE);
    }

    /// Calls `f` for every disc in cell `c`.
    #[inline]
    pub fn for_each_in(&self, c: usize, mut f: impl FnMut(usize)) {
        let mut k = self.head[c];
        while k != NONE {
            f(k as usize);
            k = self.next[k as usize];
        }
    }

    /// The neighbour of `(cx, cz)` at offset `(dx, dz)` in {-1, 0, 1}, wrapping
    /// periodic directions; `None` past a wall. Builds the block table once;
    /// the hot loop reads [`CellList::block`] instead.
    #[inline]
    pub fn neighbour(&self, cx: usize, cz: usize, dx: isize, dz: isize) -> Option<usize> {
        let wrap = |c: usize, d: isize, n: usize| -> usize {
            let c = c as isize + d;
            if c < 0 {
                (c + n as isize) as usize
            } else if c >= n as isize {
                (c - n as isize) as usize
            } else {
                c as usize
            }
        };
        let x = wrap(cx, dx, self.nx);
        let z = cz as isize + dz;
        let z = if self.periodic_z {
            wrap(cz, dz, self.nz)
        } else if z < 0 || z >= self.nz as isize {
            return None;
        } else {
            z as usize
        };
        Some(self.index(x, z))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn insert_remove_relocate() {
        let mut c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 4);
        for i in 0..4 {
            c.insert(i, 0);
        }
        c.relocate(2, 5);
        c.remove(0);
        let mut in0 = vec![];
        c.for_each_in(0, |i| in0.push(i));
        in0.sort();
        assert_eq!(in0, vec![1, 3]);
        let mut in5 = vec![];
        c.for_each_in(5, |i| in5.push(i));
        assert_eq!(in5, vec![2]);
    }

    #[test]
    fn neighbours_wrap_in_x_and_stop_at_walls() {
        let c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 0);
        assert_eq!(c.neighbour(0, 0, -1, 0), Some(c.index(9, 0)));
        assert_eq!(c.neighbour(0, 0, 0, -1), None);
        let p = CellList::new(10.0, 10.0, 1.0, 1.0, true, 0);
        assert_eq!(p.neighbour(0, 0, 0, -1), Some(p.index(0, 9)));
    }

    #[test]
    fn blocks_and_face_rows() {
        let c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 0);
        let b = c.block(c.index(0, 0));
        assert_eq!(b[4] as usize, c.index(0, 0));
        assert_eq!(b[3] as usize, c.index(9, 0));
        assert_eq!(b[0..3], [NONE; 3]);
        // Crossing +x from (0, 5) into (1, 5): the new column is x = 2.
        let new = c.block(c.index(1, 5));
        let row: Vec<_> = FACE_ROW[1].iter().map(|&k| new[k] as usize).collect();
        assert_eq!(row, vec![c.index(2, 4), c.index(2, 5), c.index(2, 6)]);
        let old = c.block(c.index(0, 5));
        assert!(row.iter().all(|r| !old.contains(&(*r as u32))));
    }

    #[test]
    fn periodic_sides_keep_four_cells_whatever_the_cell_size() {
        let c = CellList::new(8.0, 30.0, 1.0, 5.0, false, 0);
        assert_eq!((c.nx, c.nz), (4, 6));
    }
}
