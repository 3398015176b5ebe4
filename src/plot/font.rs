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
