//! Colours shared by every view, so that a series has one colour everywhere in a recording.

use rerun::Color;
use ridecheck_machine::{Model, Series};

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

/// Shades of a case, as multiples of the base colour's distance from mid grey: case 0 at 55 %,
/// case 1 at 145 %, ..., repeating after five cases.
const CASE_SHADES: [f64; 5] = [0.55, 1.45, 0.775, 1.225, 1.0];

/// The shade of `rgb` for the case of index `case` (see [`CASE_SHADES`]).
pub fn shade(rgb: [u8; 3], case: usize) -> [u8; 3] {
    let s = CASE_SHADES[case % CASE_SHADES.len()];
    rgb.map(|c| (128.0 + s * (c as f64 - 128.0)).clamp(0.0, 255.0).round() as u8)
}

/// The colours of one recording: each model its base colour ([`model_rgb`]), and in a multi-case
/// scenario each case a shade of it ([`shade`]) by the case's index, the order in which the cases
/// first appear in the runs, bars and sweeps.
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
            .chain(content.sweeps.iter().flat_map(|s| s.series.iter().map(|(s, _)| s)));
        let mut cases: Vec<String> = Vec::new();
        for case in series.filter_map(|s| s.case.as_ref()) {
            if !cases.contains(case) {
                cases.push(case.clone());
            }
        }
        Palette { cases }
    }

    /// The colour of `series`: its model's, shaded by its case if it has one.
    pub fn rgb(&self, series: &Series) -> [u8; 3] {
        let base = model_rgb(series.model);
        match &series.case {
            None => base,
            Some(case) => {
                // A case not met by `of` (a palette built for other content) comes after the known ones.
                let index = self.cases.iter().position(|c| c == case).unwrap_or(self.cases.len());
                shade(base, index)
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

    #[test]
    fn models_have_distinct_colours_and_cases_distinct_shades() {
        for (i, a) in Model::ALL.iter().enumerate() {
            for b in &Model::ALL[i + 1..] {
                assert_ne!(model_rgb(*a), model_rgb(*b), "{a} {b}");
            }
        }
        let palette = Palette {
            cases: vec!["forced-sine".into(), "bump-front-right".into()],
        };
        let twin = |case: Option<&str>| palette.rgb(&Series::with_case(Model::Twin, case));
        assert_eq!(twin(None), [255, 127, 14], "a single case keeps the base colour");
        assert_eq!(twin(Some("forced-sine")), shade([255, 127, 14], 0));
        assert_ne!(twin(Some("forced-sine")), twin(Some("bump-front-right")));
        assert_ne!(twin(Some("forced-sine")), twin(None));
    }

    #[test]
    fn tire_colours_mark_negative_force() {
        assert_eq!(tire_color(-0.1).to_array(), [230, 0, 230, 255]);
        assert_ne!(tire_color(0.0).to_array(), tire_color(-0.1).to_array());
        assert_eq!(tire_color(1.0).to_array(), [30, 170, 60, 255]);
    }
}
