//! The colour maps are the published viridis and RdBu maps, with their designed properties.

use dg_render::ColourMap;

use crate::common::{close, lightness, tolerance};

fn hex(rgb: u32) -> [u8; 3] {
    [(rgb >> 16) as u8, (rgb >> 8) as u8, rgb as u8]
}

#[test]
fn endpoints_are_those_of_the_published_maps() {
    let tol = tolerance::SPLINE;
    // viridis (matplotlib): first and last entries of its table.
    let seq = ColourMap::Sequential;
    assert!(
        close(seq.colour(0.0), hex(0x440154), tol),
        "{:?}",
        seq.colour(0.0)
    );
    assert!(
        close(seq.colour(1.0), hex(0xfde725), tol),
        "{:?}",
        seq.colour(1.0)
    );
    // RdBu (ColorBrewer, 11 classes) reversed: blue for negative, red for positive.
    let div = ColourMap::Diverging;
    assert!(
        close(div.colour(-1.0), hex(0x053061), tol),
        "{:?}",
        div.colour(-1.0)
    );
    assert!(
        close(div.colour(1.0), hex(0x67001f), tol),
        "{:?}",
        div.colour(1.0)
    );
}

#[test]
fn viridis_lightness_rises_monotonically() {
    // 50 steps: each raises L by about 1/80, above the lightness of one 8-bit step.
    let n = 50;
    let l: Vec<f64> = (0..=n)
        .map(|i| lightness(ColourMap::Sequential.colour(i as f64 / n as f64)))
        .collect();
    for (i, w) in l.windows(2).enumerate() {
        assert!(
            w[1] > w[0],
            "lightness falls at t = {}: {w:?}",
            i as f64 / n as f64
        );
    }
    assert!(
        l[n] - l[0] > 0.5,
        "viridis spans dark to light: {} .. {}",
        l[0],
        l[n]
    );
}

#[test]
fn diverging_map_is_symmetric_about_zero_and_near_white_there() {
    let map = ColourMap::Diverging;
    let white = map.colour(0.0);
    let spread = white.iter().max().unwrap() - white.iter().min().unwrap();
    assert!(lightness(white) > 0.95 && spread <= 6, "{white:?}");
    // ColorBrewer balanced the two halves by eye: equal lightness to within what one can see.
    let n = 40;
    let mut previous = lightness(white);
    for i in 1..=n {
        let t = i as f64 / n as f64;
        let (pos, neg) = (map.colour(t), map.colour(-t));
        let (lp, ln) = (lightness(pos), lightness(neg));
        assert!(
            (lp - ln).abs() < tolerance::JUST_NOTICEABLE_LIGHTNESS,
            "t = {t}: L(+t) = {lp}, L(-t) = {ln}"
        );
        // Both halves darken away from 0.
        let mean = 0.5 * (lp + ln);
        assert!(mean < previous, "t = {t}");
        previous = mean;
        assert!(pos[0] > pos[2], "positive is red: {pos:?}");
        assert!(neg[2] > neg[0], "negative is blue: {neg:?}");
    }
}
