//! The embedded font. Plotters' `ab_glyph` support draws only fonts registered at run time,
//! so DejaVu Sans is registered from the bytes compiled into the binary and rendering needs
//! no system fonts.

use std::sync::OnceLock;

use plotters::style::text_anchor::Pos;
use plotters::style::{
    BLACK, Color, FontDesc, FontFamily, FontStyle, FontTransform, TextStyle, register_font,
};

/// The name text styles ask for. Plotters copies it into SVG `font-family` verbatim, where it
/// reads as a CSS list, so an SVG viewer without DejaVu falls back to its own sans-serif.
const FAMILY: &str = "DejaVu Sans, sans-serif";

/// Registers the font once per process; `false` if the embedded bytes were rejected.
pub(super) fn ensure_registered() -> bool {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    *REGISTERED
        .get_or_init(|| register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular()).is_ok())
}

/// Black text of plotters size `size` (about 1.24 times the em height, in pixels) anchored at
/// `pos`.
pub(super) fn text(size: f64, pos: Pos) -> TextStyle<'static> {
    TextStyle {
        font: FontDesc::new(FontFamily::Name(FAMILY), size, FontStyle::Normal),
        color: BLACK.to_backend_color(),
        pos,
    }
}

/// As `text`, reading upwards (for the y axis label).
pub(super) fn vertical_text(size: f64, pos: Pos) -> TextStyle<'static> {
    text(size, pos).transform(FontTransform::Rotate270)
}

/// Advance width and left side bearing of `c`, as fractions of the font size. Plotters'
/// `ab_glyph` drawing puts each glyph's ink box at the pen position, dropping the left side
/// bearing, so narrow glyphs ("1", ".", "l") crowd their left neighbour and leave a gap on
/// the right; `text::Canvas` uses these to place bitmap glyphs one by one.
pub(super) fn glyph(c: char) -> Option<(f64, f64)> {
    static TABLES: OnceLock<Option<Tables>> = OnceLock::new();
    TABLES
        .get_or_init(|| Tables::parse(dejavu::sans::regular()))
        .as_ref()?
        .glyph(c)
}

/// The few TrueType tables needed for horizontal metrics.
struct Tables {
    font: &'static [u8],
    /// Start of the Unicode BMP (format 4) character map subtable.
    cmap: usize,
    hmtx: usize,
    long_metrics: usize,
    /// Ascent minus descent in font units: what `ab_glyph` scales to the font size.
    height: f64,
}

fn u16_at(font: &[u8], at: usize) -> Option<u16> {
    Some(u16::from_be_bytes([*font.get(at)?, *font.get(at + 1)?]))
}

fn u32_at(font: &[u8], at: usize) -> Option<usize> {
    Some((usize::from(u16_at(font, at)?) << 16) | usize::from(u16_at(font, at + 2)?))
}

impl Tables {
    fn parse(font: &'static [u8]) -> Option<Tables> {
        let tables = usize::from(u16_at(font, 4)?);
        let find = |tag: &[u8]| {
            (0..tables)
                .map(|i| 12 + 16 * i)
                .find(|&at| font.get(at..at + 4) == Some(tag))
                .and_then(|at| u32_at(font, at + 8))
        };
        let (cmap, hhea, hmtx) = (find(b"cmap")?, find(b"hhea")?, find(b"hmtx")?);
        let ascent = f64::from(u16_at(font, hhea + 4)? as i16);
        let descent = f64::from(u16_at(font, hhea + 6)? as i16);
        let long_metrics = usize::from(u16_at(font, hhea + 34)?);
        let bmp = (0..usize::from(u16_at(font, cmap + 2)?))
            .map(|i| cmap + 4 + 8 * i)
            .find(|&at| u16_at(font, at) == Some(3) && u16_at(font, at + 2) == Some(1))
            .and_then(|at| Some(cmap + u32_at(font, at + 4)?))
            .filter(|&sub| u16_at(font, sub) == Some(4))?;
        Some(Tables {
            font,
            cmap: bmp,
            hmtx,
            long_metrics,
            height: ascent - descent,
        })
    }

    /// The glyph index of `c` in the format 4 map (segments sorted by their last code).
    fn glyph_id(&self, c: char) -> Option<usize> {
        let (font, sub) = (self.font, self.cmap);
        let c = u16::try_from(u32::from(c)).ok()?;
        let seg_x2 = usize::from(u16_at(font, sub + 6)?);
        let ends = sub + 14;
        let (starts, deltas) = (ends + seg_x2 + 2, ends + 2 * seg_x2 + 2);
        let ranges = deltas + seg_x2;
        let i = (0..seg_x2 / 2).find(|i| u16_at(font, ends + 2 * i).is_some_and(|e| e >= c))?;
        let start = u16_at(font, starts + 2 * i)?;
        if c < start {
            return None;
        }
        let delta = u16_at(font, deltas + 2 * i)?;
        let range = usize::from(u16_at(font, ranges + 2 * i)?);
        let id = if range == 0 {
            c.wrapping_add(delta)
        } else {
            let at = ranges + 2 * i + range + 2 * usize::from(c - start);
            match u16_at(font, at)? {
                0 => return None,
                g => g.wrapping_add(delta),
            }
        };
        Some(usize::from(id))
    }

    fn glyph(&self, c: char) -> Option<(f64, f64)> {
        let id = self.glyph_id(c)?;
        let n = self.long_metrics;
        let advance = u16_at(self.font, self.hmtx + 4 * id.min(n.checked_sub(1)?))?;
        let bearing = if id < n {
            u16_at(self.font, self.hmtx + 4 * id + 2)?
        } else {
            u16_at(self.font, self.hmtx + 4 * n + 2 * (id - n))?
        };
        Some((
            f64::from(advance) / self.height,
            f64::from(bearing as i16) / self.height,
        ))
    }
}
