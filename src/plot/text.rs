//! Text on a drawing area. SVG gets whole strings (the viewer lays them out); bitmaps get
//! glyph-by-glyph drawing at positions from the font's own metrics, because plotters'
//! bitmap text drops each glyph's left side bearing and spaces "1/100" as "1 /1 00".

use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontTransform, TextStyle};

use super::draw::DrawError;
use super::font;

/// A drawing area plus how its text must be drawn.
pub(super) struct Canvas<'a, DB: DrawingBackend> {
    pub area: &'a DrawingArea<DB, Shift>,
    glyphwise: bool,
}

impl<'a, DB: DrawingBackend> Canvas<'a, DB> {
    /// `glyphwise` for bitmap backends.
    pub fn new(area: &'a DrawingArea<DB, Shift>, glyphwise: bool) -> Self {
        Canvas { area, glyphwise }
    }

    /// Width and height of `text` laid out horizontally; zero for empty text.
    pub fn text_size(&self, text: &str, style: &TextStyle) -> Result<(f64, f64), DrawError> {
        if text.is_empty() {
            return Ok((0.0, 0.0));
        }
        let (w, h) = self.area.estimate_text_size(text, style)?;
        Ok((f64::from(w), f64::from(h)))
    }

    /// Draws `text` anchored at `at` as `style.pos` says, reading upwards if the style is
    /// rotated by 270 degrees.
    pub fn text(&self, text: &str, style: &TextStyle, at: (f64, f64)) -> Result<(), DrawError> {
        let pixel = |(x, y): (f64, f64)| (x.round() as i32, y.round() as i32);
        let size = style.font.get_size();
        let pens = self.glyphwise.then(|| pens(text, size)).flatten();
        let Some((pens, width)) = pens else {
            self.area.draw_text(text, style, pixel(at))?;
            return Ok(());
        };
        // Plotters' layout box: the text's advance wide, size / 1.24 high.
        let height = size / 1.24;
        let along = match style.pos.h_pos {
            HPos::Left => 0.0,
            HPos::Center => width / 2.0,
            HPos::Right => width,
        };
        let across = match style.pos.v_pos {
            VPos::Top => 0.0,
            VPos::Center => height / 2.0,
            VPos::Bottom => height,
        };
        let upwards = matches!(style.font.get_transform(), FontTransform::Rotate270);
        let glyph_style = style.pos(Pos::new(HPos::Left, VPos::Top));
        let mut buf = [0u8; 4];
        for (c, pen) in text.chars().zip(pens) {
            let start = if upwards {
                (at.0 - across, at.1 + along - pen)
            } else {
                (at.0 - along + pen, at.1 - across)
            };
            self.area
                .draw_text(c.encode_utf8(&mut buf), &glyph_style, pixel(start))?;
        }
        Ok(())
    }
}

/// Where each glyph's ink box starts along the line (pen position plus left side bearing,
/// rounded the way the rasterizer rounds its box), and the total advance; `None` if the font
/// lacks a character, in which case the text is left to plotters whole.
fn pens(text: &str, size: f64) -> Option<(Vec<f64>, f64)> {
    let mut pen = 0.0f64;
    let mut starts = Vec::with_capacity(text.len());
    for c in text.chars() {
        let (advance, bearing) = font::glyph(c)?;
        starts.push(pen.round() + (bearing * size).floor());
        pen += advance * size;
    }
    Some((starts, pen))
}
