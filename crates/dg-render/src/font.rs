//! A small built-in bitmap font (5×9 cells: 7 rows above the baseline, 2 for descenders),
//! designed for this crate, for colour-bar labels and titles.

use std::collections::HashMap;
use std::sync::OnceLock;

use crate::image::{Image, Rgb};

/// Width of a glyph cell in font pixels (without the one-pixel gap between characters).
pub const GLYPH_WIDTH: u32 = 5;
/// Height of a glyph cell in font pixels (7 above the baseline, 2 below).
pub const GLYPH_HEIGHT: u32 = 9;
/// Horizontal advance per character in font pixels.
pub const ADVANCE: u32 = GLYPH_WIDTH + 1;

/// The glyphs: each is up to 9 rows of 5 characters, `#` for ink, separated by spaces.
const GLYPHS: &[(char, &str)] = &[
    ('0', ".###. #...# #..## #.#.# ##..# #...# .###."),
    ('1', "..#.. .##.. ..#.. ..#.. ..#.. ..#.. .###."),
    ('2', ".###. #...# ....# ...#. ..#.. .#... #####"),
    ('3', "##### ...#. ..#.. ...#. ....# #...# .###."),
    ('4', "...#. ..##. .#.#. #..#. ##### ...#. ...#."),
    ('5', "##### #.... ####. ....# ....# #...# .###."),
    ('6', "..##. .#... #.... ####. #...# #...# .###."),
    ('7', "##### ....# ...#. ..#.. .#... .#... .#..."),
    ('8', ".###. #...# #...# .###. #...# #...# .###."),
    ('9', ".###. #...# #...# .#### ....# ...#. .##.."),
    ('-', "..... ..... ..... .###. ..... ..... ....."),
    ('+', "..... ..#.. ..#.. ##### ..#.. ..#.. ....."),
    ('.', "..... ..... ..... ..... ..... .##.. .##.."),
    (',', "..... ..... ..... ..... ..... .##.. .##.. ..#.. .#..."),
    (':', "..... .##.. .##.. ..... .##.. .##.. ....."),
    ('_', "..... ..... ..... ..... ..... ..... ..... #####"),
    ('(', "...#. ..#.. .#... .#... .#... ..#.. ...#."),
    (')', ".#... ..#.. ...#. ...#. ...#. ..#.. .#..."),
    ('[', ".###. .#... .#... .#... .#... .#... .###."),
    (']', ".###. ...#. ...#. ...#. ...#. ...#. .###."),
    ('=', "..... ..... ##### ..... ##### ..... ....."),
    ('/', "....# ....# ...#. ..#.. .#... #.... #...."),
    ('|', "..#.. ..#.. ..#.. ..#.. ..#.. ..#.. ..#.."),
    ('*', "..... ..#.. #.#.# .###. #.#.# ..#.. ....."),
    ('%', "##... ##..# ...#. ..#.. .#... #..## ...##"),
    ('\'', "..#.. ..#.. .#... ..... ..... ..... ....."),
    ('^', "..#.. .#.#. #...# ..... ..... ..... ....."),
    (' ', ""),
    ('A', ".###. #...# #...# ##### #...# #...# #...#"),
    ('B', "####. #...# #...# ####. #...# #...# ####."),
    ('C', ".###. #...# #.... #.... #.... #...# .###."),
    ('D', "###.. #..#. #...# #...# #...# #..#. ###.."),
    ('E', "##### #.... #.... ####. #.... #.... #####"),
    ('F', "##### #.... #.... ####. #.... #.... #...."),
    ('G', ".###. #...# #.... #.### #...# #...# .####"),
    ('H', "#...# #...# #...# ##### #...# #...# #...#"),
    ('I', ".###. ..#.. ..#.. ..#.. ..#.. ..#.. .###."),
    ('J', "..### ...#. ...#. ...#. ...#. #..#. .##.."),
    ('K', "#...# #..#. #.#.. ##... #.#.. #..#. #...#"),
    ('L', "#.... #.... #.... #.... #.... #.... #####"),
    ('M', "#...# ##.## #.#.# #.#.# #...# #...# #...#"),
    ('N', "#...# #...# ##..# #.#.# #..## #...# #...#"),
    ('O', ".###. #...# #...# #...# #...# #...# .###."),
    ('P', "####. #...# #...# ####. #.... #.... #...."),
    ('Q', ".###. #...# #...# #...# #.#.# #..#. .##.#"),
    ('R', "####. #...# #...# ####. #.#.. #..#. #...#"),
    ('S', ".#### #.... #.... .###. ....# ....# ####."),
    ('T', "##### ..#.. ..#.. ..#.. ..#.. ..#.. ..#.."),
    ('U', "#...# #...# #...# #...# #...# #...# .###."),
    ('V', "#...# #...# #...# #...# #...# .#.#. ..#.."),
    ('W', "#...# #...# #...# #.#.# #.#.# #.#.# .#.#."),
    ('X', "#...# #...# .#.#. ..#.. .#.#. #...# #...#"),
    ('Y', "#...# #...# .#.#. ..#.. ..#.. ..#.. ..#.."),
    ('Z', "##### ....# ...#. ..#.. .#... #.... #####"),
    ('a', "..... ..... .###. ....# .#### #...# .####"),
    ('b', "#.... #.... ####. #...# #...# #...# ####."),
    ('c', "..... ..... .###. #.... #.... #...# .###."),
    ('d', "....# ....# .#### #...# #...# #...# .####"),
    ('e', "..... ..... .###. #...# ##### #.... .###."),
    ('f', "..##. .#..# .#... ###.. .#... .#... .#..."),
    ('g', "..... ..... .#### #...# #...# #...# .#### ....# .###."),
    ('h', "#.... #.... #.##. ##..# #...# #...# #...#"),
    ('i', "..#.. ..... .##.. ..#.. ..#.. ..#.. .###."),
    ('j', "...#. ..... ..##. ...#. ...#. ...#. ...#. #..#. .##.."),
    ('k', "#.... #.... #..#. #.#.. ##... #.#.. #..#."),
    ('l', ".##.. ..#.. ..#.. ..#.. ..#.. ..#.. .###."),
    ('m', "..... ..... ##.#. #.#.# #.#.# #.#.# #.#.#"),
    ('n', "..... ..... #.##. ##..# #...# #...# #...#"),
    ('o', "..... ..... .###. #...# #...# #...# .###."),
    ('p', "..... ..... ####. #...# #...# #...# ####. #.... #...."),
    ('q', "..... ..... .#### #...# #...# #...# .#### ....# ....#"),
    ('r', "..... ..... #.##. ##..# #.... #.... #...."),
    ('s', "..... ..... .#### #.... .###. ....# ####."),
    ('t', ".#... .#... ###.. .#... .#... .#..# ..##."),
    ('u', "..... ..... #...# #...# #...# #..## .##.#"),
    ('v', "..... ..... #...# #...# #...# .#.#. ..#.."),
    ('w', "..... ..... #...# #...# #.#.# #.#.# .#.#."),
    ('x', "..... ..... #...# .#.#. ..#.. .#.#. #...#"),
    ('y', "..... ..... #...# #...# #...# #...# .#### ....# .###."),
    ('z', "..... ..... ##### ...#. ..#.. .#... #####"),
];

/// Drawn for characters the font does not have.
const MISSING: &str = "##### #...# #...# #...# #...# #...# #####";

/// One glyph: a bit mask per row, bit 4 is the leftmost column.
type Bitmap = [u8; GLYPH_HEIGHT as usize];

fn parse(rows: &str) -> Bitmap {
    let mut bitmap = [0u8; GLYPH_HEIGHT as usize];
    for (r, row) in rows
        .split_whitespace()
        .enumerate()
        .take(GLYPH_HEIGHT as usize)
    {
        for (c, ch) in row.chars().enumerate().take(GLYPH_WIDTH as usize) {
            if ch == '#' {
                bitmap[r] |= 1 << (GLYPH_WIDTH as usize - 1 - c);
            }
        }
    }
    bitmap
}

fn table() -> &'static HashMap<char, Bitmap> {
    static TABLE: OnceLock<HashMap<char, Bitmap>> = OnceLock::new();
    TABLE.get_or_init(|| GLYPHS.iter().map(|&(c, rows)| (c, parse(rows))).collect())
}

fn bitmap(c: char) -> Bitmap {
    table().get(&c).copied().unwrap_or_else(|| parse(MISSING))
}

/// Whether the font has a glyph for `c` (others are drawn as a box).
pub fn has_glyph(c: char) -> bool {
    table().contains_key(&c)
}

/// Width in image pixels of `text` drawn at integer `scale`.
pub fn text_width(text: &str, scale: u32) -> u32 {
    let n = u32::try_from(text.chars().count()).unwrap_or(u32::MAX);
    n.saturating_mul(ADVANCE)
        .saturating_sub(1)
        .saturating_mul(scale)
}

/// Height in image pixels of one line of text above the baseline (7 font rows) at `scale`.
pub fn cap_height(scale: u32) -> u32 {
    scale.saturating_mul(7)
}

/// Draws `text` with its top-left corner at `(x, y)` (image pixels); each font pixel becomes a
/// `scale × scale` block. Pixels outside the image are clipped.
pub fn draw_text(image: &mut Image, text: &str, x: i64, y: i64, scale: u32, colour: Rgb) {
    let s = i64::from(scale.max(1));
    let mut gx = x;
    for ch in text.chars() {
        // Characters right of the image draw nothing.
        if gx >= i64::from(image.width()) {
            break;
        }
        for (r, bits) in bitmap(ch).iter().enumerate() {
            for c in 0..GLYPH_WIDTH as usize {
                if bits & (1 << (GLYPH_WIDTH as usize - 1 - c)) != 0 {
                    let (px, py) = (gx + c as i64 * s, y.saturating_add(r as i64 * s));
                    image.fill_rect(px, py, s, s, colour);
                }
            }
        }
        gx = gx.saturating_add(i64::from(ADVANCE) * s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::image::WHITE;

    #[test]
    fn every_glyph_is_well_formed_and_unique() {
        let mut seen = std::collections::HashSet::new();
        for &(c, rows) in GLYPHS {
            assert!(seen.insert(c), "glyph {c:?} defined twice");
            let rows: Vec<&str> = rows.split_whitespace().collect();
            assert!(rows.len() <= GLYPH_HEIGHT as usize, "{c:?}: too many rows");
            for row in &rows {
                assert_eq!(row.len(), GLYPH_WIDTH as usize, "{c:?}: row {row:?}");
                assert!(row.chars().all(|x| x == '#' || x == '.'), "{c:?}");
            }
            assert_eq!(
                c == ' ',
                parse(GLYPHS.iter().find(|g| g.0 == c).unwrap().1) == [0; 9]
            );
        }
    }

    #[test]
    fn the_characters_of_numbers_and_quantity_names_exist() {
        for c in "0123456789-+.e:,_()abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ".chars() {
            assert!(has_glyph(c), "missing {c:?}");
        }
        // Distinct characters look different.
        let digits: std::collections::HashSet<Bitmap> = "0123456789".chars().map(bitmap).collect();
        assert_eq!(digits.len(), 10);
    }

    #[test]
    fn drawn_text_occupies_its_measured_box() {
        let mut img = Image::new(100, 40, WHITE);
        let black = [0, 0, 0];
        draw_text(&mut img, "-1.5e3", 10, 5, 2, black);
        let w = text_width("-1.5e3", 2);
        let (mut xmin, mut xmax, mut ymin, mut ymax) = (u32::MAX, 0, u32::MAX, 0);
        for y in 0..40 {
            for x in 0..100 {
                if img.pixel(x, y) == black {
                    xmin = xmin.min(x);
                    xmax = xmax.max(x);
                    ymin = ymin.min(y);
                    ymax = ymax.max(y);
                }
            }
        }
        assert!(
            xmin >= 10 && xmax < 10 + w,
            "ink {xmin}..{xmax} outside 10..{}",
            10 + w
        );
        assert!(ymin >= 5 && ymax < 5 + cap_height(2));
        // Unknown characters still draw something (a box), and clipping never panics.
        let mut small = Image::new(4, 4, WHITE);
        draw_text(&mut small, "\u{263a}", -3, -3, 3, black);
        draw_text(&mut small, "\u{263a}", 2, 2, 1, black);
        assert_eq!(small.pixel(2, 2), black);
        draw_text(&mut small, "long text", i64::MIN, i64::MAX, u32::MAX, black);
        assert_eq!(text_width("ab", u32::MAX), u32::MAX);
        assert_eq!(text_width("", 3), 0);
    }
}
