//! Colours shared by every view, so that a series has one colour everywhere in a recording.

use crate::{Model, Series};
use rerun::Color;

use crate::RecordingContent;

/// The base colour of a model's series, boxes and bars: `analytic` blue, `twin` orange,
/// `unilateral` green, the printed eq. (7) red (the matplotlib "tab10" colours, easy to tell apart).
pub fn model_rgb(model: Model) -> [u8; 3] {
    match model {
        Model::Analytic => [31, 119, 180],
        Model::Twin => [255, 127, 14],
        Model::Unilateral => [44, 160, 44],
        Model::PrintedEq7 => [214, 39, 40],
    }
}

/// Hues of the cases of a multi-case scenario, in the order the cases first appear: the "tab10"
/// colours without their grey (kept for reference lines), repeating after nine cases.
const CASE_HUES: [[u8; 3]; 9] = [
    [31, 119, 180],
    [255, 127, 14],
    [44, 160, 44],
    [214, 39, 40],
    [148, 103, 189],
    [140, 86, 75],
    [227, 119, 194],
    [188, 189, 34],
    [23, 190, 207],
];

/// How far a model's shade of its case's hue goes towards black (< 0) or white (> 0): the analytic
/// (reference) run darker, the twin lighter, the unilateral twin lighter still, as "tab20" pairs a
/// dark and a light shade of each hue.
fn model_shade(model: Model) -> f64 {
    match model {
        Model::Analytic => -0.25,
        Model::Twin => 0.35,
        Model::Unilateral => 0.65,
        Model::PrintedEq7 => 0.0,
    }
}

/// `rgb` moved towards black (`s` < 0) or white (`s` > 0) by the fraction |s|.
pub fn shade(rgb: [u8; 3], s: f64) -> [u8; 3] {
    let target = if s < 0.0 { 0.0 } else { 255.0 };
    let s = s.abs().min(1.0);
    rgb.map(|c| (c as f64 + s * (target - c as f64)).round() as u8)
}

/// Names of [`CASE_HUES`], for titles that say which colour is which case.
const CASE_HUE_NAMES: [&str; 9] = [
    "blue", "orange", "green", "red", "purple", "brown", "pink", "olive", "cyan",
];

/// The name of the hue of the case of index `case` ([`case_rgb`]): `blue`, `orange`, ...
pub fn case_hue_name(case: usize) -> &'static str {
    CASE_HUE_NAMES[case % CASE_HUE_NAMES.len()]
}

/// The hue of the case of index `case` ([`CASE_HUES`]).
pub fn case_rgb(case: usize) -> [u8; 3] {
    CASE_HUES[case % CASE_HUES.len()]
}

/// Colour of reference lines (the static load): the grey of "tab10".
pub const REFERENCE_LINE_RGB: [u8; 3] = [170, 170, 170];

/// Colour of the suspension lines of the 3-D scene (chassis corner to wheel centre): a dark grey,
/// apart from the tires' load colours ([`tire_color`]).
pub const SUSPENSION_LINE_RGB: [u8; 3] = [80, 80, 80];

/// The colours of one recording: in a single-case scenario each model its base colour
/// ([`model_rgb`]); in a multi-case scenario each case its own hue ([`case_rgb`], by the order in
/// which the cases first appear in the runs, bars, sweeps, spectra and signals) and each model a shade of it
/// ([`model_shade`]: analytic dark, twin light).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Palette {
    cases: Vec<String>,
}

impl Palette {
    /// The palette of `content`.
    pub fn of(content: &RecordingContent) -> Palette {
        let series = content
            .runs
            .iter()
            .map(|r| &r.series)
            .chain(content.bars.iter().flat_map(|b| b.series.iter().map(|(s, _)| s)))
            .chain(content.sweeps.iter().flat_map(|s| s.series.iter().map(|(s, _)| s)))
            .chain(content.spectra.iter().flat_map(|s| s.series.iter().map(|(s, _)| s)))
            .chain(content.signals.iter().flat_map(|s| s.series.iter().map(|(s, _, _)| s)));
        let mut cases: Vec<String> = Vec::new();
        for case in series.filter_map(|s| s.case.as_ref()) {
            if !cases.contains(case) {
                cases.push(case.clone());
            }
        }
        Palette { cases }
    }

    /// The colour of `series`: its model's, or for a case its case's hue in its model's shade.
    pub fn rgb(&self, series: &Series) -> [u8; 3] {
        match &series.case {
            None => model_rgb(series.model),
            Some(case) => {
                // A case not met by `of` (a palette built for other content) comes after the known ones.
                let index = self.cases.iter().position(|c| c == case).unwrap_or(self.cases.len());
                shade(case_rgb(index), model_shade(series.model))
            }
        }
    }

    /// [`Palette::rgb`] as a rerun colour.
    pub fn color(&self, series: &Series) -> Color {
        let [r, g, b] = self.rgb(series);
        Color::from_rgb(r, g, b)
    }

    /// [`Palette::rgb`] with transparency `alpha` (0 transparent, 255 opaque).
    pub fn color_alpha(&self, series: &Series, alpha: u8) -> Color {
        let [r, g, b] = self.rgb(series);
        Color::from_unmultiplied_rgba(r, g, b, alpha)
    }

    /// The index of `case` among the recording's cases (its hue, [`case_rgb`]), if it has it.
    pub fn case_index(&self, case: &str) -> Option<usize> {
        self.cases.iter().position(|c| c == case)
    }

    /// Whether the recording has more than one case (so that views are split by case).
    pub fn is_multi_case(&self) -> bool {
        self.cases.len() > 1
    }
}

/// Colour of a tire by its total force relative to its static load (`ratio` = F / F_static):
/// magenta below zero (the tire would pull the ground), yellow at zero, green at the static load,
/// blue at twice the static load and beyond.
pub fn tire_color(ratio: f64) -> Color {
    const PULLS: [u8; 3] = [230, 0, 230];
    const ZERO: [u8; 3] = [240, 200, 0];
    const STATIC: [u8; 3] = [30, 170, 60];
    const DOUBLE: [u8; 3] = [20, 60, 220];
    let rgb = if !ratio.is_finite() || ratio < 0.0 {
        PULLS
    } else if ratio <= 1.0 {
        lerp(ZERO, STATIC, ratio)
    } else {
        lerp(STATIC, DOUBLE, (ratio - 1.0).min(1.0))
    };
    Color::from_rgb(rgb[0], rgb[1], rgb[2])
}

/// Colour of the road at height `h_m` for a road whose largest |h| is `peak_m`: grey when flat,
/// towards brown for bumps and towards blue for holes.
pub fn terrain_color(h_m: f64, peak_m: f64) -> Color {
    const FLAT: [u8; 3] = [150, 150, 140];
    const UP: [u8; 3] = [160, 90, 30];
    const DOWN: [u8; 3] = [40, 80, 170];
    let s = if peak_m > 0.0 {
        (h_m / peak_m).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let rgb = if s >= 0.0 {
        lerp(FLAT, UP, s)
    } else {
        lerp(FLAT, DOWN, -s)
    };
    Color::from_rgb(rgb[0], rgb[1], rgb[2])
}

fn lerp(a: [u8; 3], b: [u8; 3], s: f64) -> [u8; 3] {
    let s = s.clamp(0.0, 1.0);
    [0, 1, 2].map(|i| (a[i] as f64 + s * (b[i] as f64 - a[i] as f64)).round() as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Hue of an RGB colour, degrees.
    fn hue_deg(rgb: [u8; 3]) -> f64 {
        let [r, g, b] = rgb.map(|c| c as f64 / 255.0);
        let (max, min) = (r.max(g).max(b), r.min(g).min(b));
        let d = max - min;
        let h = if d == 0.0 {
            0.0
        } else if max == r {
            ((g - b) / d).rem_euclid(6.0)
        } else if max == g {
            (b - r) / d + 2.0
        } else {
            (r - g) / d + 4.0
        };
        60.0 * h
    }

    #[test]
    fn models_have_distinct_colours_and_cases_distinct_hues() {
        for (i, a) in Model::ALL.iter().enumerate() {
            for b in &Model::ALL[i + 1..] {
                assert_ne!(model_rgb(*a), model_rgb(*b), "{a} {b}");
            }
        }
        let palette = Palette {
            cases: vec!["forced-sine".into(), "bump-front-right".into()],
        };
        let rgb = |model, case: Option<&str>| palette.rgb(&Series::with_case(model, case));
        assert_eq!(
            rgb(Model::Twin, None),
            [255, 127, 14],
            "a single case keeps the base colour"
        );
        // Each case its own hue; analytic and twin of a case two shades of it (the shades keep
        // the hue up to the rounding of 8-bit channels: a few degrees at most).
        const SAME_HUE_DEG: f64 = 4.0;
        for case in ["forced-sine", "bump-front-right"] {
            let (a, t) = (rgb(Model::Analytic, Some(case)), rgb(Model::Twin, Some(case)));
            assert_ne!(a, t, "{case}: analytic and twin differ");
            assert!((hue_deg(a) - hue_deg(t)).abs() < SAME_HUE_DEG, "{case}: {a:?} {t:?}");
            let lightness = |c: [u8; 3]| c.iter().map(|&x| x as u32).sum::<u32>();
            assert!(lightness(a) < lightness(t), "{case}: the analytic shade is the darker");
        }
        let hue = |case| hue_deg(rgb(Model::Twin, Some(case)));
        assert!(
            (hue("forced-sine") - hue("bump-front-right")).abs() > 10.0 * SAME_HUE_DEG,
            "two cases, two hues"
        );
        // Nine cases, nine hues, all apart from each other and from the reference-line grey.
        for i in 0..CASE_HUES.len() {
            assert_ne!(case_rgb(i), REFERENCE_LINE_RGB);
            for j in i + 1..CASE_HUES.len() {
                assert_ne!(case_rgb(i), case_rgb(j));
            }
        }
    }

    /// Euclidean distance of two 8-bit RGB colours.
    fn rgb_distance(a: [u8; 4], b: [u8; 4]) -> f64 {
        (0..3).map(|i| (a[i] as f64 - b[i] as f64).powi(2)).sum::<f64>().sqrt()
    }

    /// What the tire colours are for: a tire that would pull the ground (F < 0, or a force that is
    /// not a number) shows one colour, far from every colour of a pushing tire; a pushing tire's
    /// colour moves smoothly with its load, so that no load reads as a jump, and zero, the static
    /// load and twice it are told apart.
    #[test]
    fn tire_colours_mark_negative_force() {
        // Apart at a glance: about 40 % of the largest RGB distance (441).
        const DISTINCT_RGB: f64 = 180.0;
        // Largest change of one channel for a 1 % change of load: the steepest ramp (zero to static
        // load, 210 levels per unit) is 2.1, plus one level of rounding.
        const SMOOTH_PER_PERCENT: i32 = 4;
        let pulls = tire_color(-0.1).to_array();
        for r in [-1e-9, -0.5, -1.0, -1e300, f64::NEG_INFINITY, f64::NAN, f64::INFINITY] {
            assert_eq!(tire_color(r).to_array(), pulls, "ratio {r}: not the pulling colour");
        }
        let pushing: Vec<[u8; 4]> = (0..=300).map(|i| tire_color(i as f64 / 100.0).to_array()).collect();
        for (i, c) in pushing.iter().enumerate() {
            let d = rgb_distance(*c, pulls);
            assert!(
                d > DISTINCT_RGB,
                "ratio {}: {c:?} only {d:.0} from the pulling {pulls:?}",
                i as f64 / 100.0
            );
        }
        for (i, w) in pushing.windows(2).enumerate() {
            let step = (0..3).map(|j| (w[1][j] as i32 - w[0][j] as i32).abs()).max().unwrap();
            assert!(
                step <= SMOOTH_PER_PERCENT,
                "ratio {}: jumps by {step}",
                i as f64 / 100.0
            );
        }
        let [zero, load, double] = [0.0, 1.0, 2.0].map(|r| tire_color(r).to_array());
        for (a, b) in [(zero, load), (load, double), (zero, double)] {
            assert!(rgb_distance(a, b) > DISTINCT_RGB, "{a:?} and {b:?} look alike");
        }
        // Beyond twice the static load the colour stays that of twice it.
        assert_eq!(tire_color(5.0).to_array(), double);
        assert_eq!(tire_color(1e300).to_array(), double);
    }
}
