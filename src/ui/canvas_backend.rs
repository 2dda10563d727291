//! A plotters backend for an HTML canvas that sets the context's styles only when they change.
//!
//! plotters-canvas 0.3.1 (which this replaces) formats a colour as text and hands it to the
//! context before every line, rectangle and label, and the font, alignment and baseline before
//! every label: hundreds of strings decoded from wasm per slider move for the three charts, most
//! of them the same grid colour again. Here each style is kept and set again only when it
//! differs, which leaves the drawing calls, and so the pixels, as they were
//! (`tests/web_canvas.rs` compares both backends pixel for pixel). The drawing itself follows plotters-canvas (MIT licence): the same calls in the same
//! order, lines on whole pixels moved by half a pixel so that they are sharp.

use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A drawing failure reported by the canvas.
#[derive(Debug, thiserror::Error)]
#[error("canvas: {0}")]
pub struct CanvasError(String);

fn canvas_error(error: JsValue) -> DrawingErrorKind<CanvasError> {
    let text = error.as_string().unwrap_or_else(|| format!("{error:?}"));
    DrawingErrorKind::DrawingError(CanvasError(text))
}

/// A colour as the context's style text is made from: RGB and the alpha's bits.
type ColorKey = ((u8, u8, u8), u64);

fn color_key(color: BackendColor) -> ColorKey {
    (color.rgb, color.alpha.to_bits())
}

fn css_color(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

/// The styles last set on the context by this backend (`None`: not known).
#[derive(Default)]
struct Styles {
    stroke: Option<(ColorKey, u32)>,
    fill: Option<ColorKey>,
    font: Option<String>,
    align: Option<&'static str>,
    baseline: Option<&'static str>,
}

/// A plotters backend drawing on a canvas's 2D context.
pub struct Canvas2dBackend {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
    styles: Styles,
}

impl Canvas2dBackend {
    /// A backend on `canvas`, or `None` if it has no 2D context.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Canvas2dBackend> {
        let context = canvas.get_context("2d").ok()??.dyn_into().ok()?;
        Some(Canvas2dBackend { canvas, context, styles: Styles::default() })
    }

    fn set_line_style(&mut self, style: &impl BackendStyle) {
        let wanted = (color_key(style.color()), style.stroke_width());
        if self.styles.stroke != Some(wanted) {
            self.context.set_stroke_style_str(&css_color(style.color()));
            self.context.set_line_width(f64::from(style.stroke_width()));
            self.styles.stroke = Some(wanted);
        }
    }

    fn set_fill(&mut self, color: BackendColor) {
        if self.styles.fill != Some(color_key(color)) {
            self.context.set_fill_style_str(&css_color(color));
            self.styles.fill = Some(color_key(color));
        }
    }

    /// The fill colour for a filled shape, else the line style for its outline.
    fn set_paint(&mut self, style: &impl BackendStyle, fill: bool) {
        if fill {
            self.set_fill(style.color());
        } else {
            self.set_line_style(style);
        }
    }

    fn set_text_style(&mut self, style: &impl BackendTextStyle) {
        let anchor = style.anchor();
        let baseline = match anchor.v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        };
        if self.styles.baseline != Some(baseline) {
            self.context.set_text_baseline(baseline);
            self.styles.baseline = Some(baseline);
        }
        let align = match anchor.h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        };
        if self.styles.align != Some(align) {
            self.context.set_text_align(align);
            self.styles.align = Some(align);
        }
        self.set_fill(style.color());
        let font =
            format!("{} {}px {}", style.style().as_str(), style.size(), style.family().as_str());
        if self.styles.font.as_deref() != Some(font.as_str()) {
            self.context.set_font(&font);
            self.styles.font = Some(font);
        }
    }

    /// Moves along the current path through `points`, from the first.
    fn trace(&self, mut points: impl Iterator<Item = BackendCoord>) -> bool {
        let Some(start) = points.next() else { return false };
        self.context.move_to(f64::from(start.0), f64::from(start.1));
        for next in points {
            self.context.line_to(f64::from(next.0), f64::from(next.1));
        }
        true
    }
}

/// Horizontal and vertical lines on whole pixels, moved by half a pixel so that a one-pixel
/// line covers one row or column (as plotters-canvas draws them).
fn sharp_line(from: BackendCoord, to: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let (mut from, mut to) =
        ((f64::from(from.0), f64::from(from.1)), (f64::from(to.0), f64::from(to.1)));
    if from.0 == to.0 {
        from.0 -= 0.5;
        to.0 -= 0.5;
    }
    if from.1 == to.1 {
        from.1 -= 0.5;
        to.1 -= 0.5;
    }
    (from, to)
}

impl DrawingBackend for Canvas2dBackend {
    type ErrorType = CanvasError;

    fn get_size(&self) -> (u32, u32) {
        (self.canvas.width(), self.canvas.height())
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        Ok(())
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        Ok(())
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.set_fill(color);
        self.context.fill_rect(f64::from(point.0), f64::from(point.1), 1.0, 1.0);
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (from, to) = sharp_line(from, to);
        self.set_line_style(style);
        self.context.begin_path();
        self.context.move_to(from.0, from.1);
        self.context.line_to(to.0, to.1);
        self.context.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (x, y) = (f64::from(upper_left.0), f64::from(upper_left.1));
        let (width, height) =
            (f64::from(bottom_right.0 - upper_left.0), f64::from(bottom_right.1 - upper_left.1));
        self.set_paint(style, fill);
        if fill {
            self.context.fill_rect(x, y, width, height);
        } else {
            self.context.stroke_rect(x, y, width, height);
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.set_line_style(style);
        self.context.begin_path();
        self.trace(path.into_iter());
        self.context.stroke();
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.set_fill(style.color());
        self.context.begin_path();
        if self.trace(path.into_iter()) {
            self.context.close_path();
        }
        self.context.fill();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.set_paint(style, fill);
        self.context.begin_path();
        let (x, y, r) = (f64::from(center.0), f64::from(center.1), f64::from(radius));
        self.context.arc(x, y, r, 0.0, std::f64::consts::TAU).map_err(canvas_error)?;
        if fill {
            self.context.fill();
        } else {
            self.context.stroke();
        }
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let quarter_turns = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 1.0,
            FontTransform::Rotate180 => 2.0,
            FontTransform::Rotate270 => 3.0,
        };
        let (x, y) = (f64::from(pos.0), f64::from(pos.1));
        if quarter_turns == 0.0 {
            self.set_text_style(style);
            return self.context.fill_text(text, x, y).map_err(canvas_error);
        }
        self.context.save();
        let drawn = self
            .context
            .translate(x, y)
            .and_then(|()| self.context.rotate(quarter_turns * std::f64::consts::FRAC_PI_2));
        // Styles set between save and restore are undone by the restore: forget them.
        self.set_text_style(style);
        let drawn = drawn.and_then(|()| self.context.fill_text(text, 0.0, 0.0));
        self.context.restore();
        self.styles = Styles::default();
        drawn.map_err(canvas_error)
    }
}
