//! Tests of the ISO 8608 roads: classes, band integrals, quadratures, synthesis and tables.

use super::coherence::*;
use super::synthesis::*;
use super::*;
use crate::toml_table;
use crate::{Machine, Terrain, TerrainSpec, Wheel};
use realfft::RealFftPlanner;
use std::path::Path;

/// Relative accuracy of the quadratures (trapezoid rules cut at e^-50 of their peak, exponentially
/// convergent): well above the rounding of their sums of a few hundred terms (about 1e-14).
const QUADRATURE_TOLERANCE: f64 = 1e-12;

/// The test roads: class C, the ISO band, 5 cm samples (7 per shortest wavelength, allowed) so
/// that 4 km roads stay quick to synthesise.
fn test_road(tracks: TrackRelation, seed: u64) -> RandomRoad {
    RandomRoad {
        dx_m: 0.05,
        seed,
        tracks,
        ..RandomRoad::of_class(RoadClass::C)
    }
}

/// Length of the statistical test roads, m, and their number (seeds 1..=ROADS).
const TEST_LENGTH_M: f64 = 4000.0;
const ROADS: u64 = 8;
/// The half track of the isotropic tests, m (tracks 2 m apart, about a wheel loader's).
const HALF_TRACK_M: f64 = 1.0;

/// The part of a generated track past the fade-in (lead 0).
fn past_fade<'a>(road: &RandomRoad, track: &'a [f64]) -> &'a [f64] {
    &track[(road.fade_in_m / road.dx_m).ceil() as usize + 1..]
}

/// Welch estimates over segments of `segment` samples (Hann window, half overlapping):
/// per frequency bin j (n = j / (segment dx)), the sums over segments of the one-sided G_aa, G_bb
/// and Re G_ab (each scaled as 2 dx |X|^2 / sum w^2), and the number of segments.
struct Welch {
    dn: f64,
    aa: Vec<f64>,
    bb: Vec<f64>,
    ab: Vec<f64>,
    segments: usize,
}

impl Welch {
    fn new(segment: usize, dx: f64) -> Welch {
        Welch {
            dn: 1.0 / (segment as f64 * dx),
            aa: vec![0.0; segment / 2 + 1],
            bb: vec![0.0; segment / 2 + 1],
            ab: vec![0.0; segment / 2 + 1],
            segments: 0,
        }
    }

    fn add(&mut self, a: &[f64], b: &[f64], dx: f64) {
        let segment = 2 * (self.aa.len() - 1);
        let window: Vec<f64> = (0..segment)
            .map(|i| 0.5 * (1.0 - (2.0 * PI * i as f64 / segment as f64).cos()))
            .collect();
        let w2: f64 = window.iter().map(|w| w * w).sum();
        let mut planner = RealFftPlanner::<f64>::new();
        let forward = planner.plan_fft_forward(segment);
        let mut start = 0;
        while start + segment <= a.len().min(b.len()) {
            let spectrum = |x: &[f64]| {
                let mut input: Vec<f64> = x[start..start + segment]
                    .iter()
                    .zip(&window)
                    .map(|(x, w)| x * w)
                    .collect();
                let mut out = forward.make_output_vec();
                forward.process(&mut input, &mut out).unwrap();
                out
            };
            let (xa, xb) = (spectrum(a), spectrum(b));
            let scale = 2.0 * dx / w2;
            for j in 0..xa.len() {
                self.aa[j] += scale * xa[j].norm_sqr();
                self.bb[j] += scale * xb[j].norm_sqr();
                self.ab[j] += scale * (xa[j] * xb[j].conj()).re;
            }
            self.segments += 1;
            start += segment / 2;
        }
    }

    /// The bins with lo <= n < hi.
    fn bins(&self, lo: f64, hi: f64) -> std::ops::Range<usize> {
        (lo / self.dn).ceil() as usize..(hi / self.dn).ceil() as usize
    }

    /// Estimated variance of track a between lo and hi, m^2.
    fn variance_a(&self, lo: f64, hi: f64) -> f64 {
        self.bins(lo, hi).map(|j| self.aa[j]).sum::<f64>() * self.dn / self.segments as f64
    }

    /// Estimated coherence Re G_ab / sqrt(G_aa G_bb) over the bins between lo and hi.
    fn coherence(&self, lo: f64, hi: f64) -> f64 {
        let r = self.bins(lo, hi);
        let ab: f64 = r.clone().map(|j| self.ab[j]).sum();
        let aa: f64 = r.clone().map(|j| self.aa[j]).sum();
        let bb: f64 = r.map(|j| self.bb[j]).sum();
        ab / (aa * bb).sqrt()
    }

    /// Effective number of independent estimates between lo and hi: bins x segments, over 1.5 for
    /// the correlation of neighbouring Hann bins (the half overlap of the segments is nearly free).
    fn dof(&self, lo: f64, hi: f64) -> f64 {
        self.bins(lo, hi).len() as f64 * self.segments as f64 / 1.5
    }
}

/// Welch estimates over the test roads of `tracks` (seeds 1..=ROADS), left against right.
fn welch_of(tracks: TrackRelation) -> Welch {
    let mut welch = Welch::new(4096, 0.05);
    for seed in 1..=ROADS {
        let road = test_road(tracks, seed);
        let p = road.generate(TEST_LENGTH_M, HALF_TRACK_M, 0.0);
        welch.add(past_fade(&road, &p.left_m), past_fade(&road, &p.right_m), road.dx_m);
    }
    welch
}

#[test]
fn classes_are_the_geometric_means_of_iso_8608() {
    assert_eq!(RoadClass::A.gd_n0_m3(), 16e-6);
    assert_eq!(RoadClass::H.gd_n0_m3(), 262144e-6);
    for pair in RoadClass::ALL.windows(2) {
        assert_eq!(pair[1].gd_n0_m3(), 4.0 * pair[0].gd_n0_m3(), "{:?}", pair);
    }
    assert_eq!("D".parse(), Ok(RoadClass::D));
    assert_eq!("d".parse::<RoadClass>(), Err(NotARoadClass("d".to_string())));
    assert!("I".parse::<RoadClass>().is_err());
}

#[test]
fn band_integrals_in_closed_form() {
    let road = RandomRoad::of_class(RoadClass::C);
    // w = 2: Gd(n0) n0^2 (1 / n_min - 1 / n_max).
    let expected = 256e-6 * 0.01 * (1.0 / 0.011 - 1.0 / 2.83);
    assert!((road.band_variance_m2() / expected - 1.0).abs() < 1e-14);
    // w = 1 (the logarithm) and w next to it agree: no cancellation in the general form.
    let w1 = RandomRoad { waviness: 1.0, ..road };
    let near = RandomRoad {
        waviness: 1.0 + 1e-9,
        ..road
    };
    let log_form = 256e-6 * 0.1 * (2.83f64 / 0.011).ln();
    assert!((w1.band_variance_m2() / log_form - 1.0).abs() < 1e-14);
    // The two differ by d/dw of the integral times 1e-9, a few parts in 1e9.
    const NEAR_W1_TOLERANCE: f64 = 1e-8;
    assert!((near.band_variance_m2() / log_form - 1.0).abs() < NEAR_W1_TOLERANCE);
    // Intervals add up.
    let split = road.variance_between_m2(0.011, 0.3) + road.variance_between_m2(0.3, 2.83);
    assert!((split / road.band_variance_m2() - 1.0).abs() < 1e-14);
}

#[test]
fn gamma_and_bessel_quadratures_are_exact_where_closed_forms_exist() {
    let close = |a: f64, b: f64| (a / b - 1.0).abs() < QUADRATURE_TOLERANCE;
    // Gamma(1/2) = sqrt(pi), Gamma(1) = 1, Gamma(3/2) = sqrt(pi) / 2, Gamma(5) = 24.
    assert!(close(ln_gamma(0.5).exp(), PI.sqrt()));
    assert!(ln_gamma(1.0).abs() < QUADRATURE_TOLERANCE);
    assert!(close(ln_gamma(1.5).exp(), 0.5 * PI.sqrt()));
    assert!(close(ln_gamma(5.0).exp(), 24.0));
    assert!(close(ln_gamma(0.01).exp(), ln_gamma(1.01).exp() / 0.01));
    for x in [1e-4, 0.01, 0.3, 1.0, 4.0, 30.0, 300.0] {
        // K_1/2(x) = sqrt(pi / (2 x)) e^-x and K_3/2(x) = K_1/2(x) (1 + 1 / x) (DLMF §10.39).
        let k_half = (PI / (2.0 * x)).sqrt() * (-x).exp();
        assert!(close(ln_bessel_k(0.5, x).exp(), k_half), "K_1/2({x})");
        assert!(close(ln_bessel_k(1.5, x).exp(), k_half * (1.0 + 1.0 / x)), "K_3/2({x})");
    }
}

#[test]
fn isotropic_coherence_has_its_closed_forms() {
    let road = |w: f64| RandomRoad {
        waviness: w,
        ..test_road(TrackRelation::Isotropic, 1)
    };
    let b = 2.0;
    for n in [0.0, 0.001, 0.03, 0.1, 0.3, 1.0, 2.83] {
        let x = 2.0 * PI * n * b;
        let g1 = road(1.0).coherence(n, b);
        let g2 = road(2.0).coherence(n, b);
        let g3 = road(3.0).coherence(n, b);
        // w = 1: e^-x; w = 3: (1 + x) e^-x (half-integer Bessel functions); w = 2 in between.
        assert!((g1 - (-x).exp()).abs() < QUADRATURE_TOLERANCE, "w = 1, n = {n}");
        assert!(
            (g3 - (1.0 + x) * (-x).exp()).abs() < QUADRATURE_TOLERANCE,
            "w = 3, n = {n}"
        );
        assert!(g1 <= g2 && g2 <= g3 && g2 <= 1.0, "w = 2, n = {n}: {g1} {g2} {g3}");
    }
    // Smoother roads (larger w) keep their long waves across the road: 1 at n = 0, falling.
    assert_eq!(road(2.0).coherence(0.0, b), 1.0);
    assert!(road(2.0).coherence(0.1, b) > road(2.0).coherence(0.2, b));
    let identical = test_road(TrackRelation::Identical, 1);
    let independent = test_road(TrackRelation::Independent, 1);
    assert_eq!((identical.coherence(0.5, b), independent.coherence(0.5, b)), (1.0, 0.0));
}

/// The sample count of a road (the FFT length is `ridecheck_signal::fft_length`, tested there).
#[test]
fn sample_counts_cover_the_length() {
    assert_eq!(sample_count(1000.0, 0.01), 100_001);
    assert_eq!(sample_count(0.001, 0.01), 2);
}

#[test]
fn same_seed_same_road_and_different_seeds_differ() {
    let road = RandomRoad {
        seed: 7,
        ..RandomRoad::of_class(RoadClass::D)
    };
    let a = road.generate(300.0, HALF_TRACK_M, 2.5);
    let b = road.generate(300.0, HALF_TRACK_M, 2.5);
    let bits = |v: &[f64]| v.iter().map(|h| h.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&a.left_m), bits(&b.left_m));
    assert_eq!(bits(&a.right_m), bits(&b.right_m));
    let c = RandomRoad { seed: 8, ..road }.generate(300.0, HALF_TRACK_M, 2.5);
    let rms = road.band_variance_m2().sqrt();
    let largest_difference = a
        .left_m
        .iter()
        .zip(&c.left_m)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(largest_difference > rms, "{largest_difference} vs rms {rms}");
    // The left track does not depend on the relation of the tracks.
    let independent = RandomRoad {
        tracks: TrackRelation::Independent,
        ..road
    }
    .generate(300.0, HALF_TRACK_M, 2.5);
    assert_eq!(bits(&a.left_m), bits(&independent.left_m));
    // The profile: samples every dx from 0 to (at least) the length.
    assert_eq!((a.x0_m, a.dx_m, a.samples()), (0.0, 0.01, 30_001));
}

#[test]
fn one_period_holds_exactly_the_band_variance_bin_by_bin() {
    // Over a whole synthesis period the cosines are orthogonal: the mean square is the sum of the
    // bins' variances, which the bin integrals make the band integral; likewise for any octave.
    let road = test_road(TrackRelation::Isotropic, 3);
    let samples = sample_count(1000.0, road.dx_m);
    // (The right track of an isotropic road mixes two phases per cosine: its variance is the
    // band's on average only, which the statistical tests check.)
    let (left, _) = road.synthesise(samples, 2.0 * HALF_TRACK_M, usize::MAX);
    assert!(left.len() >= JITTER_REFINEMENT * samples);
    let mean_square = |x: &[f64]| x.iter().map(|h| h * h).sum::<f64>() / x.len() as f64;
    // Rounding of a sum of about 1e5 squares and of the FFT: far below 1e-9.
    const PARSEVAL_TOLERANCE: f64 = 1e-9;
    assert!((mean_square(&left) / road.band_variance_m2() - 1.0).abs() < PARSEVAL_TOLERANCE);
    // Octave by octave: the FFT of the period gives back each cosine; a band's power is the
    // integral of Gd over it, up to the two bins cut by its edges (at most the variance of the
    // bin at each edge).
    let n_fft = left.len();
    let period_m = n_fft as f64 * road.dx_m;
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(n_fft);
    let mut input = left.clone();
    let mut spectrum = forward.make_output_vec();
    forward.process(&mut input, &mut spectrum).unwrap();
    let bin_n = JITTER_REFINEMENT as f64 / period_m;
    let mut lo: f64 = 0.011;
    while lo < 2.83 {
        let hi = (2.0 * lo).min(2.83);
        let power: f64 = spectrum
            .iter()
            .enumerate()
            .filter(|(m, _)| (lo..hi).contains(&(*m as f64 / period_m)))
            .map(|(_, c)| 2.0 * c.norm_sqr() / (n_fft as f64).powi(2))
            .sum();
        let expected = road.variance_between_m2(lo, hi);
        let edges = road.variance_between_m2(lo, lo + bin_n) + road.variance_between_m2(hi - bin_n, hi);
        assert!(
            (power - expected).abs() <= edges,
            "[{lo}, {hi}): {power} vs {expected} +- {edges}"
        );
        lo = hi;
    }
}

#[test]
fn a_class_road_has_its_variance_and_spectrum() {
    // Variance: the mean square of each road past the fade-in, averaged over the roads, against
    // the band integral. For a Gaussian road of PSD G the mean square over a length L scatters
    // with the relative sigma sqrt(int G^2 dn / L) / int G dn (1 / sqrt(3 n_min L) for w = 2,
    // dominated by the longest waves); over ROADS roads it is sqrt(ROADS) smaller. Fixed
    // amplitudes only lower it. 4 sigma.
    let road = test_road(TrackRelation::Isotropic, 1);
    let (n_min, n_max) = road.band_cycles_m;
    let steps = 100_000;
    let g2: f64 = (0..steps)
        .map(|i| {
            let n = n_min + (i as f64 + 0.5) * (n_max - n_min) / steps as f64;
            road.gd_m3(n).powi(2) * (n_max - n_min) / steps as f64
        })
        .sum();
    let length_m = TEST_LENGTH_M - road.fade_in_m;
    let sigma = (g2 / length_m).sqrt() / road.band_variance_m2() / (ROADS as f64).sqrt();
    let variance_tolerance = 4.0 * sigma;
    let mut mean_square = 0.0;
    for seed in 1..=ROADS {
        let r = test_road(TrackRelation::Isotropic, seed);
        let p = r.generate(TEST_LENGTH_M, HALF_TRACK_M, 0.0);
        for track in [&p.left_m, &p.right_m] {
            let t = past_fade(&r, track);
            mean_square += t.iter().map(|h| h * h).sum::<f64>() / t.len() as f64 / (2 * ROADS) as f64;
        }
    }
    let ratio = mean_square / road.band_variance_m2();
    assert!(
        (ratio - 1.0).abs() < variance_tolerance,
        "variance ratio {ratio}, tolerance {variance_tolerance}"
    );
    // Spectrum: the Welch estimate of the variance in octave bands against the band integral.
    // 4 sigma of the estimate (sigma = 1 / sqrt(effective estimates)), plus 3 % for the Hann
    // window's leakage across the band edges of a spectrum falling as n^-2 (its main lobe spans
    // 4 bins, a tenth of the lowest octave).
    const LEAKAGE: f64 = 0.03;
    let welch = welch_of(TrackRelation::Isotropic);
    for (lo, hi) in [(0.1, 0.2), (0.2, 0.4), (0.4, 0.8), (0.8, 1.6), (1.4, 2.8)] {
        let ratio = welch.variance_a(lo, hi) / road.variance_between_m2(lo, hi);
        let tolerance = 4.0 / welch.dof(lo, hi).sqrt() + LEAKAGE;
        assert!(
            (ratio - 1.0).abs() < tolerance,
            "[{lo}, {hi}): ratio {ratio}, tolerance {tolerance}"
        );
    }
}

#[test]
fn identical_tracks_are_equal_and_independent_ones_uncorrelated() {
    let identical = test_road(TrackRelation::Identical, 2).generate(500.0, HALF_TRACK_M, 1.0);
    assert_eq!(identical.left_m, identical.right_m);
    // The coherence estimate of independent tracks scatters about 0 with sigma 1 / sqrt(2 dof)
    // (a real part of a normalised cross-spectrum); 4 sigma.
    let welch = welch_of(TrackRelation::Independent);
    for (lo, hi) in [(0.05, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.8), (0.8, 1.6)] {
        let coherence = welch.coherence(lo, hi);
        let tolerance = 4.0 / (2.0 * welch.dof(lo, hi)).sqrt();
        assert!(
            coherence.abs() < tolerance,
            "[{lo}, {hi}): {coherence}, tolerance {tolerance}"
        );
    }
}

#[test]
fn isotropic_tracks_have_the_model_coherence() {
    // The estimate over a band against the model averaged over the same bins with the weights of
    // the estimate (the spectrum, n^-2). Its sigma is (1 - g^2) / sqrt(2 dof) (the real part of
    // a coherence estimate about a real g); 4 sigma.
    let welch = welch_of(TrackRelation::Isotropic);
    let road = test_road(TrackRelation::Isotropic, 1);
    for n in [0.04, 0.1, 0.2] {
        let (lo, hi) = (0.9 * n, 1.1 * n);
        let bins = welch.bins(lo, hi);
        let weight: f64 = bins.clone().map(|j| road.gd_m3(j as f64 * welch.dn)).sum();
        let model: f64 = bins
            .map(|j| {
                let n = j as f64 * welch.dn;
                road.gd_m3(n) * road.coherence(n, 2.0 * HALF_TRACK_M)
            })
            .sum::<f64>()
            / weight;
        let estimate = welch.coherence(lo, hi);
        let tolerance = 4.0 * (1.0 - model * model) / (2.0 * welch.dof(lo, hi)).sqrt();
        assert!(
            (estimate - model).abs() < tolerance,
            "n = {n}: estimate {estimate}, model {model}, tolerance {tolerance}"
        );
    }
}

#[test]
fn the_road_is_level_under_the_lead_and_fades_in_smoothly() {
    let road = RandomRoad {
        seed: 5,
        ..RandomRoad::of_class(RoadClass::E)
    };
    let (length_m, lead_m) = (200.0, 3.2);
    let p = road.generate(length_m, HALF_TRACK_M, lead_m);
    let samples = p.samples();
    let (raw_left, raw_right) = road.synthesise(samples, 2.0 * HALF_TRACK_M, samples);
    for (track, raw) in [(&p.left_m, &raw_left), (&p.right_m, &raw_right)] {
        for (i, h) in track.iter().enumerate() {
            let x = i as f64 * road.dx_m;
            assert_eq!(*h, raw[i] * fade_weight((x - lead_m) / road.fade_in_m), "x = {x}");
            if x <= lead_m {
                assert_eq!(*h, 0.0);
            }
        }
    }
    // The ramp starts at 0 with slope 0 and ends at 1 with slope 0: one-sided differences over a
    // step s are (pi^2 / 4) s at most (the curvature pi^2 / 2 of the raised cosine).
    let s = 1e-4;
    let bound = PI * PI / 4.0 * s;
    assert_eq!((fade_weight(0.0), fade_weight(1.0)), (0.0, 1.0));
    assert!((fade_weight(s) - fade_weight(0.0)) / s <= bound);
    assert!((fade_weight(1.0) - fade_weight(1.0 - s)) / s <= bound);
    assert!((fade_weight(0.5) - 0.5).abs() < 1e-15);
    // Without a fade-in the road drops to 0 at the end of the lead: continuous.
    let abrupt = RandomRoad { fade_in_m: 0.0, ..road };
    let q = abrupt.generate(length_m, HALF_TRACK_M, 3.2);
    let start = 320;
    assert!(q.left_m[..=start].iter().all(|h| *h == 0.0));
    assert!(q.left_m[start + 1] != 0.0);
    assert_eq!(q.left_m[start + 1], raw_left[start + 1] - raw_left[start]);
}

#[test]
fn a_random_spec_puts_the_machine_on_level_road() {
    let machine = Machine::paper_mmt45();
    let spec = TerrainSpec::Random(RandomRoad::of_class(RoadClass::D));
    let terrain = spec.resolve_run(&machine, 4.0).unwrap();
    let Terrain::Profile(ref p) = terrain else {
        panic!("a random road resolves to a profile")
    };
    assert_eq!(p.x0_m, -machine.l2_m);
    // The rear wheels stand on level road; the front ones where the fade-in begins, on the cell
    // whose far sample has risen by at most peak x (pi dx / (2 fade))^2 (the raised cosine's
    // start): a slope of at most peak x pi^2 dx / (4 fade^2).
    let road = RandomRoad::of_class(RoadClass::D);
    let slope_bound = p.peak_height_m() * PI * PI * road.dx_m / (4.0 * road.fade_in_m.powi(2));
    let rates = terrain.wheel_rates_m_s(&machine, 0.0);
    assert_eq!(
        (rates[Wheel::RearRight.index()], rates[Wheel::RearLeft.index()]),
        (0.0, 0.0)
    );
    assert!(
        rates.iter().all(|r| r.abs() <= machine.speed_m_s * slope_bound),
        "{rates:?}"
    );
    // Later the wheels feel the road, left and right differently.
    let t = 3.9;
    let z = terrain.wheel_heights_m(&machine, t);
    assert!(z.iter().all(|h| *h != 0.0), "{z:?}");
    assert_ne!(z[Wheel::FrontLeft.index()], z[Wheel::FrontRight.index()]);
}

/// Reads `[terrain]` with the given body (kind iso8608) through the spec reader and its finish().
fn read(body: &str) -> Result<RandomRoad, LoadError> {
    let text = format!("[terrain]\nkind = \"iso8608\"\n{body}");
    let mut root = toml_table::parse(Path::new("s.toml"), &text).unwrap();
    let mut t = root.table("terrain").unwrap();
    let spec = TerrainSpec::from_table(&mut t)?;
    t.finish()?;
    match spec {
        TerrainSpec::Random(road) => Ok(road),
        other => panic!("not a random road: {other:?}"),
    }
}

#[test]
fn tables_give_roads_with_defaults() {
    let road = read("class = \"C\"\n").unwrap();
    assert_eq!(road, RandomRoad::of_class(RoadClass::C));
    let road = read(
        "gd_n0_m3 = 1e-5\nwaviness = 2.5\nn_min_cycles_m = 0.05\nn_max_cycles_m = 1\nlength_m = 300\n\
         dx_m = 0.02\nseed = 42\ntracks = \"independent\"\nfade_in_m = 0\n",
    )
    .unwrap();
    assert_eq!(
        road,
        RandomRoad {
            class: None,
            gd_n0_m3: 1e-5,
            waviness: 2.5,
            band_cycles_m: (0.05, 1.0),
            length_m: Some(300.0),
            dx_m: 0.02,
            seed: 42,
            tracks: TrackRelation::Independent,
            fade_in_m: 0.0,
        }
    );
    assert!(road.describe().contains("Gd(n0) = 1e-5 m^3"), "{}", road.describe());
    let c = RandomRoad::of_class(RoadClass::C).describe();
    assert!(
        c.contains("class C") && c.contains("isotropic") && c.contains("seed 1"),
        "{c}"
    );
}

#[test]
fn a_band_beyond_the_standard_says_gd_is_extrapolated() {
    let iso = RandomRoad::of_class(RoadClass::C);
    assert_eq!(iso.extrapolated_band(), (None, None));
    assert!(iso.extrapolation_note().is_none());
    assert!(!iso.describe().contains("EXTRAPOLATED"), "{}", iso.describe());
    let wide = RandomRoad {
        band_cycles_m: (0.011, 8.0),
        ..iso
    };
    assert_eq!(wide.extrapolated_band(), (None, Some((2.83, 8.0))));
    let d = wide.describe();
    assert!(
        d.contains("Gd EXTRAPOLATED beyond ISO 8608's band (0.011-2.83 cycles/m) over 2.83-8 cycles/m"),
        "{d}"
    );
    let low = RandomRoad {
        band_cycles_m: (0.005, 2.0),
        ..iso
    };
    assert_eq!(low.extrapolated_band(), (Some((0.005, 0.011)), None));
}

#[test]
fn every_bad_key_is_named() {
    let cases: &[(&str, &str, &str)] = &[
        ("class = \"I\"\n", "class", "one of A, B, C, D, E, F, G, H"),
        ("class = \"c\"\n", "class", "not an ISO 8608 road class"),
        ("class = 3\n", "class", "expected a string"),
        ("class = \"C\"\ngd_n0_m3 = 1e-4\n", "gd_n0_m3", "not both"),
        ("", "class", "missing"),
        ("gd_n0_m3 = 0\n", "gd_n0_m3", "> 0"),
        ("gd_n0_m3 = -1e-4\n", "gd_n0_m3", "> 0"),
        ("class = \"C\"\nwaviness = 0\n", "waviness", "> 0"),
        ("class = \"C\"\nwaviness = -2\n", "waviness", "> 0"),
        ("class = \"C\"\nn_min_cycles_m = 0\n", "n_min_cycles_m", "> 0"),
        ("class = \"C\"\nn_max_cycles_m = -1\n", "n_max_cycles_m", "> 0"),
        (
            "class = \"C\"\nn_min_cycles_m = 3\n",
            "n_min_cycles_m",
            "empty or reversed",
        ),
        (
            "class = \"C\"\nn_max_cycles_m = 0.01\n",
            "n_max_cycles_m",
            "empty or reversed",
        ),
        (
            "class = \"C\"\nn_min_cycles_m = 1\nn_max_cycles_m = 0.5\n",
            "n_min_cycles_m",
            "reversed",
        ),
        (
            "class = \"C\"\nn_min_cycles_m = 1\nn_max_cycles_m = 1\n",
            "n_min_cycles_m",
            "empty",
        ),
        ("class = \"C\"\nlength_m = 0\n", "length_m", "> 0"),
        ("class = \"C\"\nlength_m = -5\n", "length_m", "> 0"),
        ("class = \"C\"\ndx_m = 0\n", "dx_m", "> 0"),
        ("class = \"C\"\ndx_m = 0.1\n", "dx_m", "samples per shortest wavelength"),
        ("class = \"C\"\nn_max_cycles_m = 30\n", "n_max_cycles_m", "use dx_m <= "),
        ("class = \"C\"\nseed = -1\n", "seed", ">= 0"),
        ("class = \"C\"\nseed = 1.5\n", "seed", "integer"),
        (
            "class = \"C\"\ntracks = \"same\"\n",
            "tracks",
            "identical, independent, isotropic",
        ),
        ("class = \"C\"\nfade_in_m = -1\n", "fade_in_m", ">= 0"),
        ("class = \"C\"\ndx_mm = 0.01\n", "dx_mm", "did you mean `terrain.dx_m`"),
    ];
    for (body, key, words) in cases {
        let err = read(body).unwrap_err();
        assert_eq!(err.key(), Some(format!("terrain.{key}").as_str()), "{body}: {err}");
        assert!(err.to_string().contains(words), "{body}: {err}");
    }
    // The largest dx the ISO band allows passes, a hair more does not.
    let dx_max = 1.0 / (MIN_SAMPLES_PER_WAVELENGTH * 2.83);
    assert!(read(&format!("class = \"C\"\ndx_m = {dx_max}\n")).is_ok());
    assert!(read(&format!("class = \"C\"\ndx_m = {}\n", dx_max * 1.001)).is_err());
}
