//! The linear system of the paper: wheel matrix B (eq. 2), M, C, K (eq. 3-5 and 7) and the road
//! forcing (eq. 6), in two variants: derived from the energies, and as printed.

use nalgebra::{Complex, Matrix3, SMatrix};
use ridecheck_machine::{Coord, Machine, Wheel};

use super::LinearPlant;

/// Which matrices to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variant {
    /// M, C, K and the road forcing derived from eq. (2)-(5) by Lagrange's equations.
    Derived,
    /// The matrices and forcing exactly as printed in eq. (6)-(7) (known to be wrong).
    PrintedEq7,
}

impl Variant {
    /// Both variants, derived first.
    pub const ALL: [Variant; 2] = [Variant::Derived, Variant::PrintedEq7];

    /// Name used in reports: `derived` or `printed_eq7`.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Derived => "derived",
            Variant::PrintedEq7 => "printed_eq7",
        }
    }
}

/// The linear system M q'' + C q' + K q = Kr z_r + Cr z_r'.
#[derive(Debug, Clone, PartialEq)]
pub struct Matrices {
    /// Which variant these are.
    pub variant: Variant,
    /// M = diag(m, J1, J2).
    pub mass: Matrix3<f64>,
    /// C.
    pub damping: Matrix3<f64>,
    /// K.
    pub stiffness: Matrix3<f64>,
    /// B, the 4x3 wheel matrix of eq. (2): delta = B q - z_r.
    pub wheel: SMatrix<f64, 4, 3>,
    /// Kr: road displacement forcing (3x4).
    pub road_stiffness: SMatrix<f64, 3, 4>,
    /// Cr: road rate forcing (3x4).
    pub road_damping: SMatrix<f64, 3, 4>,
}

impl Matrices {
    /// Builds the matrices of `variant` for `machine`.
    ///
    /// Both variants share M = diag(m, J1, J2) (the kinetic energy of eq. 3) and the wheel matrix B
    /// of eq. (2), whose row for wheel w is `Machine::corner_row(w)` = (1, x_w, s_w l), with
    /// x_w = +l1 front, -l2 rear (eq. 2 prints l1 for the rear; eq. 6 uses l2, as here) and
    /// s_w = +1 right, -1 left, so that delta = B q - z_r.
    ///
    /// - [`Variant::Derived`]: Lagrange's equations with V = (k/2) |B q - z_r|^2 (eq. 4) and
    ///   D = (c/2) |B q' - z_r'|^2 (eq. 5) give K = k B^T B, C = c B^T B, Kr = k B^T, Cr = c B^T:
    ///   ```text
    ///   K = k [ 4          2(l1 - l2)       0     ]    Kr = k [ 1    1    1    1  ]
    ///         [ 2(l1 - l2) 2(l1^2 + l2^2)   0     ]           [ l1   l1  -l2  -l2 ]
    ///         [ 0          0                4 l^2 ]           [ l   -l    l   -l  ]
    ///   ```
    ///   (columns of Kr in wheel order fd, fs, sd, ss; C and Cr the same with c for k).
    /// - [`Variant::PrintedEq7`]: K and C as printed in eq. (7), Kr and Cr read off the right-hand
    ///   side of eq. (6):
    ///   ```text
    ///   K = k [ 16          -8(l1 - l2)      0      ]   Kr = 4k [ 1    1    1    1  ]
    ///         [ -8(l1 - l2)  8(l1^2 + l2^2)  0      ]           [ l1   l1  -l2  -l2 ]
    ///         [ 0            0               16 l^2 ]           [ l    l    l    l  ]
    ///   Cr = 4c [ 1 1 1 1 ; l1 l1 l2 l2 ; l l l l ]
    ///   ```
    ///   See [`printed_eq7_departures`] for how these differ from the derived ones.
    pub fn new(machine: &Machine, variant: Variant) -> Matrices {
        let wheel = wheel_matrix(machine);
        let mass = Matrix3::from_diagonal(&nalgebra::Vector3::new(
            machine.mass_kg,
            machine.j1_pitch_kg_m2,
            machine.j2_roll_kg_m2,
        ));
        let (k, c) = (machine.k_n_m, machine.c_n_s_m);
        match variant {
            Variant::Derived => {
                // Eq. (4)-(5): V = (k/2) sum delta_i^2, D = (c/2) sum delta_i'^2 with delta = B q - z_r.
                let btb = wheel.transpose() * wheel;
                Matrices {
                    variant,
                    mass,
                    damping: btb * c,
                    stiffness: btb * k,
                    wheel,
                    road_stiffness: wheel.transpose() * k,
                    road_damping: wheel.transpose() * c,
                }
            }
            Variant::PrintedEq7 => {
                let (l1, l2, l) = (machine.l1_m, machine.l2_m, machine.half_track_m);
                // Eq. (7) as printed: the same pattern for C (with c) and K (with k).
                let printed_eq7 = |s: f64| {
                    Matrix3::new(
                        16.0 * s,
                        -8.0 * (l1 - l2) * s,
                        0.0,
                        -8.0 * (l1 - l2) * s,
                        8.0 * (l1 * l1 + l2 * l2) * s,
                        0.0,
                        0.0,
                        0.0,
                        16.0 * s * l * l,
                    )
                };
                // Right-hand side of eq. (6) as printed, columns fd, fs, sd, ss.
                #[rustfmt::skip]
                let road_stiffness = SMatrix::<f64, 3, 4>::new(
                    4.0 * k,      4.0 * k,      4.0 * k,       4.0 * k,
                    4.0 * k * l1, 4.0 * k * l1, -4.0 * k * l2, -4.0 * k * l2,
                    4.0 * k * l,  4.0 * k * l,  4.0 * k * l,   4.0 * k * l,
                );
                #[rustfmt::skip]
                let road_damping = SMatrix::<f64, 3, 4>::new(
                    4.0 * c,      4.0 * c,      4.0 * c,      4.0 * c,
                    4.0 * c * l1, 4.0 * c * l1, 4.0 * c * l2, 4.0 * c * l2,
                    4.0 * c * l,  4.0 * c * l,  4.0 * c * l,  4.0 * c * l,
                );
                Matrices {
                    variant,
                    mass,
                    damping: printed_eq7(c),
                    stiffness: printed_eq7(k),
                    wheel,
                    road_stiffness,
                    road_damping,
                }
            }
        }
    }

    /// F = B^T (3x4), the actuator input matrix of the plant without wheel coordinates: an actuator
    /// force u_w in parallel with tire w, between body corner w and the road (the limit of a
    /// massless wheel), pushes the corner up, +u_w at the corner row b_w of eq. (2).
    pub fn actuator(&self) -> SMatrix<f64, 3, 4> {
        self.wheel.transpose()
    }

    /// Diagonal of M: (m, J1, J2).
    pub fn mass_diagonal(&self) -> [f64; 3] {
        [self.mass[(0, 0)], self.mass[(1, 1)], self.mass[(2, 2)]]
    }

    /// The static response q = K^-1 Kr z_r to road heights held constant (eq. 6 with q' = q'' = 0).
    pub fn static_response(&self, road_m: [f64; 4]) -> [f64; 3] {
        let z = SMatrix::<f64, 4, 1>::from(road_m);
        let rhs = self.road_stiffness * z;
        let q = self
            .stiffness
            .cholesky()
            .expect("K is positive definite for positive k, l1, l2, l")
            .solve(&rhs);
        [q[0], q[1], q[2]]
    }
}

impl LinearPlant<3> for Matrices {
    plant_fields!(3);
    fn variant_name(&self) -> &'static str {
        self.variant.name()
    }
    /// B: the tire sits between the body corner and the road (eq. 2).
    fn tire_rows(&self) -> SMatrix<f64, 4, 3> {
        self.wheel
    }
    fn actuator(&self) -> SMatrix<f64, 3, 4> {
        Matrices::actuator(self)
    }
    /// By the 3x3 inverse.
    fn inverse_mass(&self) -> Matrix3<f64> {
        self.mass.try_inverse().expect("M = diag(m, J1, J2) with m, J1, J2 > 0")
    }
    /// By the 3x3 inverse.
    fn solve_dynamic<const C: usize>(
        dynamic: Matrix3<Complex<f64>>,
        forcing: SMatrix<Complex<f64>, 3, C>,
    ) -> Option<SMatrix<Complex<f64>, 3, C>> {
        dynamic.try_inverse().map(|inverse| inverse * forcing)
    }
}

/// B of eq. (2), 4x3: row w is `machine.corner_row(w)`, so that delta = B q - z_r.
pub fn wheel_matrix(machine: &Machine) -> SMatrix<f64, 4, 3> {
    let mut b = SMatrix::<f64, 4, 3>::zeros();
    for w in Wheel::ALL {
        let row = machine.corner_row(w);
        for (j, value) in row.into_iter().enumerate() {
            b[(w.index(), j)] = value;
        }
    }
    b
}

/// Which matrix of the system an entry belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SystemMatrix {
    /// M (3x3, columns are coordinates).
    Mass,
    /// C (3x3).
    Damping,
    /// K (3x3).
    Stiffness,
    /// Kr (3x4, columns are wheels).
    RoadStiffness,
    /// Cr (3x4).
    RoadDamping,
}

impl SystemMatrix {
    /// The symbol used in the docs: `M`, `C`, `K`, `Kr`, `Cr`.
    pub fn symbol(self) -> &'static str {
        match self {
            SystemMatrix::Mass => "M",
            SystemMatrix::Damping => "C",
            SystemMatrix::Stiffness => "K",
            SystemMatrix::RoadStiffness => "Kr",
            SystemMatrix::RoadDamping => "Cr",
        }
    }

    /// Where the printed entry comes from.
    pub fn printed_source(self) -> &'static str {
        match self {
            SystemMatrix::Mass | SystemMatrix::Damping | SystemMatrix::Stiffness => "eq. (7)",
            SystemMatrix::RoadStiffness | SystemMatrix::RoadDamping => "eq. (6)",
        }
    }

    /// Whether the columns are wheels (road forcing) rather than coordinates.
    pub fn columns_are_wheels(self) -> bool {
        matches!(self, SystemMatrix::RoadStiffness | SystemMatrix::RoadDamping)
    }
}

/// One entry where the printed system (eq. 6-7) differs from the one derived from eq. (2)-(5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Departure {
    /// The matrix.
    pub matrix: SystemMatrix,
    /// The row: the equation of this coordinate.
    pub row: Coord,
    /// The column index: a coordinate index for M, C, K, a wheel index for Kr, Cr.
    pub col: usize,
    /// The derived value (SI units).
    pub derived: f64,
    /// The printed value (SI units).
    pub printed: f64,
}

impl Departure {
    /// printed / derived, or `None` when the derived entry is zero.
    pub fn ratio(&self) -> Option<f64> {
        (self.derived != 0.0).then(|| self.printed / self.derived)
    }

    /// Whether the printed entry has the opposite sign of the derived one (both non-zero).
    pub fn sign_flipped(&self) -> bool {
        self.derived * self.printed < 0.0
    }

    /// Name of the column: the coordinate symbol (`z`, `th1`, `th2`) or the wheel label (`fd`, ...).
    pub fn col_name(&self) -> &'static str {
        if self.matrix.columns_are_wheels() {
            Wheel::ALL[self.col].paper_label()
        } else {
            Coord::ALL[self.col].symbol()
        }
    }

    /// `K[z, th1]`-style name of the entry.
    pub fn entry_name(&self) -> String {
        format!("{}[{}, {}]", self.matrix.symbol(), self.row.symbol(), self.col_name())
    }
}

/// Two entries agree when they differ by less than this fraction of the larger one: the printed and
/// derived entries are built from the same machine values by a few products, so anything beyond
/// rounding is a real difference.
pub const SAME_ENTRY_REL_TOL: f64 = 1e-12;

/// Every entry of M, C, K, Kr and Cr where the printed eq. (6)-(7) differ from the derived system,
/// computed from the two [`Matrices`] of `machine` (row-major, matrices in that order).
///
/// For the paper's machine this shows: every K and C entry 4x (so each eigenpulsation is 2x too
/// high), the roll row of Kr and Cr driven by the sum of the four road inputs (ratio -4 on the left
/// wheels) instead of right minus left, and the rear Cr entries of the pitch row +4 c l2 instead of
/// -c l2 (ratio -4). The heave-pitch coupling -8(l1 - l2) vs the derived +2(l1 - l2) (ratio -4) only
/// shows for a machine with l1 != l2: for l1 = l2 both entries are zero and are not listed.
pub fn printed_eq7_departures(machine: &Machine) -> Vec<Departure> {
    let derived = Matrices::new(machine, Variant::Derived);
    let printed = Matrices::new(machine, Variant::PrintedEq7);
    let mut out = Vec::new();
    let mut compare = |matrix: SystemMatrix, d: &[f64], p: &[f64], ncols: usize| {
        for (i, (&dv, &pv)) in d.iter().zip(p).enumerate() {
            let scale = dv.abs().max(pv.abs());
            if (dv - pv).abs() > SAME_ENTRY_REL_TOL * scale {
                out.push(Departure {
                    matrix,
                    row: Coord::ALL[i / ncols],
                    col: i % ncols,
                    derived: dv,
                    printed: pv,
                });
            }
        }
    };
    // nalgebra stores column-major; compare row-major so the list reads equation by equation.
    let rows = |m: &dyn Fn(usize, usize) -> f64, ncols: usize| -> Vec<f64> {
        (0..3).flat_map(|i| (0..ncols).map(move |j| m(i, j))).collect()
    };
    type Entry = dyn Fn(&Matrices, usize, usize) -> f64;
    let pairs: [(SystemMatrix, &Entry, usize); 5] = [
        (SystemMatrix::Mass, &|m, i, j| m.mass[(i, j)], 3),
        (SystemMatrix::Damping, &|m, i, j| m.damping[(i, j)], 3),
        (SystemMatrix::Stiffness, &|m, i, j| m.stiffness[(i, j)], 3),
        (SystemMatrix::RoadStiffness, &|m, i, j| m.road_stiffness[(i, j)], 4),
        (SystemMatrix::RoadDamping, &|m, i, j| m.road_damping[(i, j)], 4),
    ];
    for (matrix, entry, ncols) in pairs {
        let d = rows(&|i, j| entry(&derived, i, j), ncols);
        compare(matrix, &d, &rows(&|i, j| entry(&printed, i, j), ncols), ncols);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Entries are sums of a few products of the machine values: rounding only.
    const ENTRY_REL_TOL: f64 = 1e-14;

    fn coupled() -> Machine {
        Machine {
            l1_m: 1.5,
            l2_m: 2.5,
            ..Machine::paper_mmt45()
        }
    }

    #[test]
    fn derived_stiffness_matches_closed_form() {
        let m = coupled();
        let mats = Matrices::new(&m, Variant::Derived);
        let (k, l1, l2, l) = (m.k_n_m, m.l1_m, m.l2_m, m.half_track_m);
        #[rustfmt::skip]
        let expect = Matrix3::new(
            4.0 * k, 2.0 * k * (l1 - l2), 0.0,
            2.0 * k * (l1 - l2), 2.0 * k * (l1 * l1 + l2 * l2), 0.0,
            0.0, 0.0, 4.0 * k * l * l,
        );
        let err = (mats.stiffness - expect).norm() / expect.norm();
        assert!(err < ENTRY_REL_TOL, "K relative error {err:e}\n{}", mats.stiffness);
        let c_err = (mats.damping / m.c_n_s_m - mats.stiffness / m.k_n_m).norm() / mats.stiffness.norm() * m.k_n_m;
        assert!(c_err < ENTRY_REL_TOL, "C is not (c/k) K: {c_err:e}");
    }

    #[test]
    fn roll_forcing_is_right_minus_left() {
        let m = coupled();
        let mats = Matrices::new(&m, Variant::Derived);
        let kl = m.k_n_m * m.half_track_m;
        let row: Vec<f64> = (0..4).map(|j| mats.road_stiffness[(2, j)]).collect();
        assert_eq!(row, vec![kl, -kl, kl, -kl]);
    }

    #[test]
    fn departures_of_coupled_machine() {
        let m = coupled();
        let deps = printed_eq7_departures(&m);
        let find = |mat: SystemMatrix, row: Coord, col: usize| {
            deps.iter()
                .find(|d| d.matrix == mat && d.row == row && d.col == col)
                .copied()
                .unwrap_or_else(|| panic!("no departure {mat:?}[{row:?}, {col}] in {deps:#?}"))
        };
        // Every non-zero K and C entry: 4x, the coupling with the opposite sign.
        for mat in [SystemMatrix::Stiffness, SystemMatrix::Damping] {
            for (i, j) in [(0, 0), (1, 1), (2, 2)] {
                let r = find(mat, Coord::ALL[i], j).ratio().unwrap();
                assert!((r - 4.0).abs() < ENTRY_REL_TOL * 4.0, "{mat:?}[{i},{j}] ratio {r}");
            }
            let d = find(mat, Coord::Heave, 1);
            assert!(d.sign_flipped(), "{d:?}");
            assert!((d.ratio().unwrap() + 4.0).abs() < ENTRY_REL_TOL * 4.0, "{d:?}");
        }
        // Roll forcing: left wheels flipped.
        for w in [Wheel::FrontLeft, Wheel::RearLeft] {
            assert!(find(SystemMatrix::RoadStiffness, Coord::Roll, w.index()).sign_flipped());
            assert!(find(SystemMatrix::RoadDamping, Coord::Roll, w.index()).sign_flipped());
        }
        // Pitch damping forcing: rear wheels flipped, rear stiffness forcing only scaled.
        for w in [Wheel::RearRight, Wheel::RearLeft] {
            assert!(find(SystemMatrix::RoadDamping, Coord::Pitch, w.index()).sign_flipped());
            let r = find(SystemMatrix::RoadStiffness, Coord::Pitch, w.index())
                .ratio()
                .unwrap();
            assert!((r - 4.0).abs() < ENTRY_REL_TOL * 4.0);
        }
        assert!(deps.iter().all(|d| d.matrix != SystemMatrix::Mass));
        // 5 non-zero entries each in K and C, 12 each in Kr and Cr; no zero entry becomes non-zero.
        assert_eq!(deps.len(), 5 + 5 + 12 + 12, "{deps:#?}");
    }
}
