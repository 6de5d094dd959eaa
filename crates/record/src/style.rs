//! Colours and names shared by every view, so that a model has one colour everywhere.

use rerun::Color;

/// The colour of a model's series, boxes and bars: the same for a label in every recording.
///
/// `analytic` is blue, `twin` orange, `unilateral` green, the printed eq. (7) red (the
/// matplotlib "tab10" colours, easy to tell apart). A label `<model>_<case>` (multi-case scenarios)
/// gets a lighter or darker shade of its model's colour, fixed by the case name; any other label a
/// fixed colour from its name.
pub fn model_rgb(label: &str) -> [u8; 3] {
    if let Some(rgb) = base_rgb(label) {
        return rgb;
    }
    if let Some((model, case)) = label.split_once('_')
        && let Some(rgb) = base_rgb(model)
    {
        // Shades from 55 % to 145 % of the base colour's distance from mid grey.
        const SHADES: [f64; 5] = [0.55, 1.45, 0.775, 1.225, 1.0];
        let s = SHADES[name_hash(case) % SHADES.len()];
        return rgb.map(|c| (128.0 + s * (c as f64 - 128.0)).clamp(0.0, 255.0).round() as u8);
    }
    const OTHERS: [[u8; 3]; 5] = [
        [148, 103, 189],
        [140, 86, 75],
        [227, 119, 194],
        [127, 127, 127],
        [23, 190, 207],
    ];
    OTHERS[name_hash(label) % OTHERS.len()]
}

fn base_rgb(label: &str) -> Option<[u8; 3]> {
    match label {
        "analytic" => Some([31, 119, 180]),
        "twin" => Some([255, 127, 14]),
        "unilateral" => Some([44, 160, 44]),
        "printed" | "printed_eq7" | "eq7" => Some([214, 39, 40]),
        _ => None,
    }
}

fn name_hash(s: &str) -> usize {
    s.bytes()
        .fold(0usize, |h, b| h.wrapping_mul(31).wrapping_add(b as usize))
}

/// [`model_rgb`] as a rerun colour.
pub fn model_color(label: &str) -> Color {
    let [r, g, b] = model_rgb(label);
    Color::from_rgb(r, g, b)
}

/// [`model_rgb`] with transparency `alpha` (0 transparent, 255 opaque).
pub fn model_color_alpha(label: &str, alpha: u8) -> Color {
    let [r, g, b] = model_rgb(label);
    Color::from_unmultiplied_rgba(r, g, b, alpha)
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
    fn models_have_distinct_fixed_colours() {
        let labels = ["analytic", "twin", "unilateral", "printed"];
        for (i, a) in labels.iter().enumerate() {
            for b in &labels[i + 1..] {
                assert_ne!(model_rgb(a), model_rgb(b), "{a} {b}");
            }
        }
        assert_eq!(model_rgb("other"), model_rgb("other"));
    }

    #[test]
    fn tire_colours_mark_negative_force() {
        assert_eq!(tire_color(-0.1).to_array(), [230, 0, 230, 255]);
        assert_ne!(tire_color(0.0).to_array(), tire_color(-0.1).to_array());
        assert_eq!(tire_color(1.0).to_array(), [30, 170, 60, 255]);
    }
}
