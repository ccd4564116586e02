//! A design map computed a little at a time (the app's: no frame freezes), coarse first.

use super::{Cell, Grid, MapSettings};
use crate::solver::Helicopter;

/// A map computed a little at a time, coarse first: every 8th cell each way, then every 4th,
/// 2nd and the rest, so that a partial map already shows the whole neighbourhood.
#[derive(Debug, Clone)]
pub struct MapJob {
    pub grid: Grid,
    pub settings: MapSettings,
    base: Helicopter,
    order: Vec<usize>,
    next: usize,
    /// Each cell once computed (row-major, y outer); `Err` a design that does not solve.
    pub cells: Vec<Option<Result<Cell, String>>>,
}

/// The strides of the coarse-to-fine passes.
const STRIDES: [usize; 4] = [8, 4, 2, 1];

impl MapJob {
    pub fn new(grid: Grid, settings: MapSettings, base: Helicopter) -> Self {
        let (nx, ny) = (grid.x.count, grid.y.count);
        let mut order = Vec::with_capacity(nx * ny);
        let mut taken = vec![false; nx * ny];
        for stride in STRIDES {
            for j in (0..ny).step_by(stride) {
                for i in (0..nx).step_by(stride) {
                    let index = j * nx + i;
                    if let Some(t) = taken.get_mut(index)
                        && !*t
                    {
                        *t = true;
                        order.push(index);
                    }
                }
            }
        }
        Self {
            cells: vec![None; nx * ny],
            grid,
            settings,
            base,
            order,
            next: 0,
        }
    }

    /// Computes up to `count` more cells.
    pub fn advance(&mut self, count: usize) {
        for _ in 0..count {
            let Some(&index) = self.order.get(self.next) else {
                return;
            };
            self.next += 1;
            let cell = self
                .grid
                .evaluate_with(&mut self.base, &self.settings, index);
            if let Some(slot) = self.cells.get_mut(index) {
                *slot = Some(cell);
            }
        }
    }

    /// The share of cells computed, 0 to 1.
    pub fn progress(&self) -> f64 {
        self.next as f64 / self.order.len().max(1) as f64
    }

    pub fn done(&self) -> bool {
        self.next >= self.order.len()
    }

    /// Cell (i, j), or while it is not computed yet the nearest coarser one computed.
    pub fn shown(&self, i: usize, j: usize) -> Option<&Cell> {
        let nx = self.grid.x.count;
        STRIDES.iter().rev().find_map(|&s| {
            let index = (j / s * s) * nx + i / s * s;
            self.cells.get(index)?.as_ref()?.as_ref().ok()
        })
    }
}
