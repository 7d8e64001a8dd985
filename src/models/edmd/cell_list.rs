//! A uniform grid of cells at least one diameter wide, as intrusive doubly
//! linked lists, so that a disc's possible partners are in the 3 x 3 block
//! of cells around its own and moving a disc between cells is O(1).

/// Cell grid over `[0, lx) x [0, lz)`.
#[derive(Clone, Debug)]
pub(crate) struct CellList {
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
    /// Each disc's list links and cell, together in 16 bytes: one cache
    /// line touched a disc, not four.
    links: Vec<Link>,
}

/// A disc's place in the cells.
#[derive(Clone, Copy, Debug)]
#[repr(align(16))]
struct Link {
    next: u32,
    prev: u32,
    /// The cell coordinates. Neighbours are computed from these, not
    /// looked up in a table of blocks: at N = 2e5 with 1.5e6 cells such
    /// tables were 67 MB, two cache misses an event.
    cx: u32,
    cz: u32,
}

/// A face of a cell, the way a disc leaves it. The discriminant indexes
/// `FACE_ROW` and the steps of `CellList::across`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum CellFace {
    /// Towards -x.
    MinusX = 0,
    /// Towards +x.
    PlusX = 1,
    /// Towards -z.
    MinusZ = 2,
    /// Towards +z.
    PlusZ = 3,
}

impl CellFace {
    /// Every face, in discriminant order.
    pub const ALL: [Self; 4] = [Self::MinusX, Self::PlusX, Self::MinusZ, Self::PlusZ];

    /// The face ahead in x of a disc moving up (`up`, +x) or down.
    #[inline(always)]
    pub fn ahead_x(up: bool) -> Self {
        if up { Self::PlusX } else { Self::MinusX }
    }

    /// The face ahead in z of a disc moving up (`up`, +z) or down.
    #[inline(always)]
    pub fn ahead_z(up: bool) -> Self {
        if up { Self::PlusZ } else { Self::MinusZ }
    }

    /// The index of the face, `0..4`.
    #[inline(always)]
    pub fn index(self) -> usize {
        self as usize
    }
}

/// An empty link.
pub(crate) const NONE: u32 = u32::MAX;

/// For each face a disc crosses (by [`CellFace::index`]), the
/// entries of the new cell's block (see [`CellList::block`]) that were not
/// in the old cell's block: the far row or column. With at least 4 cells a
/// periodic side (see [`CellList::new`]) they are always new cells.
pub(crate) const FACE_ROW: [[usize; 3]; 4] = [[0, 3, 6], [2, 5, 8], [0, 1, 2], [6, 7, 8]];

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
    pub(crate) fn new(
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
        // Links and heads hold disc indices and cell coordinates in 32 bits,
        // with u32::MAX for "none".
        assert!(
            n_discs < NONE as usize && nx * (nz + 1) < NONE as usize,
            "{n_discs} discs in {nx} x {nz} cells do not fit the cell list's 32-bit indices"
        );
        Self {
            nx,
            nz,
            wx: lx / nx as f64,
            wz: lz / nz as f64,
            periodic_z,
            head: vec![NONE; nx * (nz + 1)],
            links: vec![
                Link {
                    next: NONE,
                    prev: NONE,
                    cx: 0,
                    cz: 0,
                };
                n_discs
            ],
        }
    }

    /// The 3 x 3 block of cells around `(cx, cz)`, in the order
    /// `(dz + 1) * 3 + (dx + 1)` (see [`FACE_ROW`]), periodic directions
    /// wrapped and cells of the empty extra row past a wall.
    #[inline]
    pub(crate) fn block(&self, cx: usize, cz: usize) -> [u32; 9] {
        let (columns, rows) = self.around(cx, cz);
        std::array::from_fn(|k| (rows[k / 3] + columns[k % 3]) as u32)
    }

    /// The row or column of `(cx, cz)`'s block new to it after crossing
    /// `face` into it: [`FACE_ROW`]`[face]` of [`CellList::block`], without
    /// computing the rest.
    #[inline]
    pub(crate) fn new_row(&self, cx: usize, cz: usize, face: CellFace) -> [u32; 3] {
        let (columns, rows) = self.around(cx, cz);
        FACE_ROW[face.index()].map(|k| (rows[k / 3] + columns[k % 3]) as u32)
    }

    /// The columns around `cx` and the first cells of the rows around
    /// `cz`, wrapped, the empty extra row past a wall.
    #[inline]
    fn around(&self, cx: usize, cz: usize) -> ([usize; 3], [usize; 3]) {
        let (nx, nz) = (self.nx, self.nz);
        let past_wall = nz * nx;
        let columns = [wrap_down(cx, nx), cx, wrap_up(cx, nx)];
        let below = if cz > 0 {
            (cz - 1) * nx
        } else if self.periodic_z {
            (nz - 1) * nx
        } else {
            past_wall
        };
        let above = if cz + 1 < nz {
            (cz + 1) * nx
        } else if self.periodic_z {
            0
        } else {
            past_wall
        };
        (columns, [below, cz * nx, above])
    }

    /// The cell across `face` of `(cx, cz)`, periodic directions wrapped; `None` past a wall. The step
    /// is looked up, not matched: the face is a coin toss to the branch
    /// predictor, while wrapping is rare.
    #[inline]
    pub(crate) fn across(&self, cx: usize, cz: usize, face: CellFace) -> Option<(usize, usize)> {
        const STEP: [(isize, isize); 4] = [(-1, 0), (1, 0), (0, -1), (0, 1)];
        let (dx, dz) = STEP[face.index()];
        let wrap = |c: isize, n: usize| -> usize {
            let n = n as isize;
            (if c < 0 {
                c + n
            } else if c >= n {
                c - n
            } else {
                c
            }) as usize
        };
        let z = cz as isize + dz;
        if !self.periodic_z && !(0..self.nz as isize).contains(&z) {
            return None;
        }
        Some((wrap(cx as isize + dx, self.nx), wrap(z, self.nz)))
    }

    /// The cell coordinates containing point `r` (clamped into the grid).
    pub(crate) fn coords_of(&self, r: [f64; 2]) -> (usize, usize) {
        let cx = ((r[0] / self.wx).floor().max(0.0) as usize).min(self.nx - 1);
        let cz = ((r[1] / self.wz).floor().max(0.0) as usize).min(self.nz - 1);
        (cx, cz)
    }

    /// The cell coordinates of disc `i`.
    #[inline]
    pub(crate) fn disc_coords(&self, i: usize) -> (usize, usize) {
        let l = &self.links[i];
        (l.cx as usize, l.cz as usize)
    }

    /// Cell index of coordinates.
    #[inline]
    pub(crate) fn index(&self, cx: usize, cz: usize) -> usize {
        cz * self.nx + cx
    }

    /// Adds disc `i` to cell `(cx, cz)`.
    pub(crate) fn insert(&mut self, i: usize, cx: usize, cz: usize) {
        let c = self.index(cx, cz);
        let h = self.head[c];
        self.links[i] = Link {
            next: h,
            prev: NONE,
            cx: cx as u32,
            cz: cz as u32,
        };
        if h != NONE {
            self.links[h as usize].prev = i as u32;
        }
        self.head[c] = i as u32;
    }

    /// Removes disc `i` from its cell.
    pub(crate) fn remove(&mut self, i: usize) {
        let Link { next, prev, cx, cz } = self.links[i];
        if prev != NONE {
            self.links[prev as usize].next = next;
        } else {
            let c = self.index(cx as usize, cz as usize);
            self.head[c] = next;
        }
        if next != NONE {
            self.links[next as usize].prev = prev;
        }
    }

    /// Moves disc `i` to cell `(cx, cz)`.
    pub(crate) fn relocate(&mut self, i: usize, cx: usize, cz: usize) {
        self.remove(i);
        self.insert(i, cx, cz);
    }

    /// Empties every cell.
    pub(crate) fn clear(&mut self) {
        self.head.fill(NONE);
    }

    /// Calls `f` for every disc in cell `c`.
    #[inline]
    pub(crate) fn for_each_in(&self, c: usize, mut f: impl FnMut(usize)) {
        let mut k = self.head[c];
        while k != NONE {
            f(k as usize);
            k = self.links[k as usize].next;
        }
    }
}

/// `c - 1` in a periodic row of `n` cells.
#[inline]
fn wrap_down(c: usize, n: usize) -> usize {
    if c == 0 { n - 1 } else { c - 1 }
}

/// `c + 1` in a periodic row of `n` cells.
#[inline]
fn wrap_up(c: usize, n: usize) -> usize {
    if c + 1 == n { 0 } else { c + 1 }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn members(c: &CellList, cell: usize) -> Vec<usize> {
        let mut m = vec![];
        c.for_each_in(cell, |i| m.push(i));
        m.sort();
        m
    }

    #[test]
    fn insert_remove_relocate() {
        let mut c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 4);
        for i in 0..4 {
            c.insert(i, 0, 0);
        }
        c.relocate(2, 5, 0);
        c.remove(0);
        assert_eq!(members(&c, 0), vec![1, 3]);
        assert_eq!(members(&c, 5), vec![2]);
        assert_eq!(c.disc_coords(2), (5, 0));
    }

    #[test]
    fn neighbours_wrap_in_x_and_stop_at_walls() {
        let c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 0);
        use CellFace::{MinusX, MinusZ, PlusX, PlusZ};
        assert_eq!(c.across(0, 0, MinusX), Some((9, 0)));
        assert_eq!(c.across(9, 3, PlusX), Some((0, 3)));
        assert_eq!(c.across(0, 0, MinusZ), None);
        assert_eq!(c.across(0, 9, PlusZ), None);
        let p = CellList::new(10.0, 10.0, 1.0, 1.0, true, 0);
        assert_eq!(p.across(0, 0, MinusZ), Some((0, 9)));
        assert_eq!(p.across(0, 9, PlusZ), Some((0, 0)));
        let b = p.block(0, 0);
        assert_eq!(b[0] as usize, p.index(9, 9));
        assert_eq!(b[8] as usize, p.index(1, 1));
    }

    #[test]
    fn blocks_and_face_rows() {
        let c = CellList::new(10.0, 10.0, 1.0, 1.0, false, 0);
        let b = c.block(0, 0);
        assert_eq!(b[4] as usize, c.index(0, 0));
        assert_eq!(b[3] as usize, c.index(9, 0));
        // Past the wall: the extra row of cells, which stays empty.
        assert!(b[0..3].iter().all(|&e| e as usize >= c.nx * c.nz));
        assert!(b[0..3].iter().all(|&e| c.head[e as usize] == NONE));
        // Crossing +x from (0, 5) into (1, 5): the new column is x = 2.
        let new = c.block(1, 5);
        let row: Vec<_> = FACE_ROW[1].iter().map(|&k| new[k] as usize).collect();
        assert_eq!(row, vec![c.index(2, 4), c.index(2, 5), c.index(2, 6)]);
        let old = c.block(0, 5);
        assert!(row.iter().all(|r| !old.contains(&(*r as u32))));
        // For every face, the new row is what the new block has and the
        // old one lacks.
        for face in CellFace::ALL {
            let (nx, nz) = c.across(4, 4, face).unwrap();
            let (old, new) = (c.block(4, 4), c.block(nx, nz));
            let fresh: Vec<u32> = new.iter().copied().filter(|e| !old.contains(e)).collect();
            let row: Vec<u32> = FACE_ROW[face.index()].iter().map(|&k| new[k]).collect();
            assert_eq!(fresh, row, "face {face:?}");
            assert_eq!(c.new_row(nx, nz, face).to_vec(), row, "face {face:?}");
        }
    }

    #[test]
    fn periodic_sides_keep_four_cells_whatever_the_cell_size() {
        let c = CellList::new(8.0, 30.0, 1.0, 5.0, false, 0);
        assert_eq!((c.nx, c.nz), (4, 6));
    }
}
