//! Telling modes apart and matching them: the kinetic-energy shares that label a mode by its
//! dominant coordinate ([`energy_shares`], [`assign_labels`]), and the nearest pulsation by log
//! ratio that matches a mode of another model to one of this model ([`nearest_pulsation`]), and
//! the pairing of the real eigenvalues of overdamped modes by their shares ([`pair_by_shares`]).

/// Kinetic-energy share of each coordinate in a mode, m_i |phi_i|^2 / sum_j m_j |phi_j|^2 (the
/// kinetic energy of eq. 3 split by coordinate): the labelling criterion, dimensionless, so it does
/// not depend on units of length and angle. `mass_diagonal` is (m, J1, J2)
/// ([`Matrices::mass_diagonal`](crate::Matrices::mass_diagonal)); `shape_abs2` is |phi_i|^2, i.e.
/// `mode.shape.map(|x| x * x)` for an undamped [`Mode`](crate::modes::Mode). The shares sum to 1; a zero
/// shape has no shares (NaN), which a mode never is.
pub fn energy_shares(mass_diagonal: [f64; 3], shape_abs2: [f64; 3]) -> [f64; 3] {
    let e = [0, 1, 2].map(|i| mass_diagonal[i] * shape_abs2[i]);
    let total: f64 = e.iter().sum();
    e.map(|x| x / total)
}

/// The six orderings of the three coordinates.
const PERMUTATIONS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// Labels three modes with distinct coordinates: the assignment (of the 6 permutations) that
/// maximizes the total kinetic-energy share; `labels[mode]` is a coordinate index.
pub fn assign_labels(shares: &[[f64; 3]; 3]) -> [usize; 3] {
    let score = |p: &[usize; 3]| (0..3).map(|m| shares[m][p[m]]).sum::<f64>();
    let mut best = PERMUTATIONS[0];
    for p in PERMUTATIONS {
        if score(&p) > score(&best) {
            best = p;
        }
    }
    best
}

/// The candidate pulsation nearest to `p_rad_s` in log ratio, |ln(candidate / p)| (so that 2p and
/// p/2 are equally far: pulsations compare by ratio, as `dln p` sensitivities do); the first of
/// equally near ones, `None` for no candidate. Pairs a mode of another model (the twin's, identified
/// from its response) with the model's mode of pulsation `p_rad_s`.
pub fn nearest_pulsation(p_rad_s: f64, candidates_rad_s: impl IntoIterator<Item = f64>) -> Option<f64> {
    candidates_rad_s
        .into_iter()
        .min_by(|a, b| (a / p_rad_s).ln().abs().total_cmp(&(b / p_rad_s).ln().abs()))
}

/// Pairs an even number of real eigenvalues (the two of each overdamped mode), each given by its
/// kinetic-energy shares over the N coordinates, so that the sum over pairs of the dot products of
/// their shares is largest (exhaustive: the few real eigenvalues of a machine); returns index pairs.
pub(crate) fn pair_by_shares<const N: usize>(shares: &[[f64; N]]) -> Vec<(usize, usize)> {
    fn best<const N: usize>(remaining: &[usize], shares: &[[f64; N]]) -> (f64, Vec<(usize, usize)>) {
        let Some((&first, rest)) = remaining.split_first() else {
            return (0.0, Vec::new());
        };
        let mut top: (f64, Vec<(usize, usize)>) = (f64::NEG_INFINITY, Vec::new());
        for (k, &other) in rest.iter().enumerate() {
            let dot: f64 = (0..N).map(|i| shares[first][i] * shares[other][i]).sum();
            let others: Vec<usize> = rest
                .iter()
                .enumerate()
                .filter(|&(j, _)| j != k)
                .map(|(_, &x)| x)
                .collect();
            let (score, mut pairs) = best(&others, shares);
            if dot + score > top.0 {
                pairs.push((first, other));
                top = (dot + score, pairs);
            }
        }
        top
    }
    let idx: Vec<usize> = (0..shares.len()).collect();
    best(&idx, shares).1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_pulsation_compares_ratios() {
        // 75 is nearer to 100 than 130 by difference (25 < 30) but farther by ratio
        // (|ln 0.75| = 0.288 > ln 1.3 = 0.262).
        assert_eq!(nearest_pulsation(100.0, [75.0, 130.0]), Some(130.0));
        // Equally near by ratio (2p and p/2): the first.
        assert_eq!(nearest_pulsation(10.0, [20.0, 5.0]), Some(20.0));
        assert_eq!(nearest_pulsation(10.0, [5.0, 20.0]), Some(5.0));
        assert_eq!(nearest_pulsation(10.0, []), None);
    }

    #[test]
    fn shares_split_the_kinetic_energy() {
        let shares = energy_shares([4000.0, 1000.0, 1000.0], [1.0, 2.0, 0.0]);
        assert_eq!(shares, [4000.0 / 6000.0, 2000.0 / 6000.0, 0.0]);
    }
}
