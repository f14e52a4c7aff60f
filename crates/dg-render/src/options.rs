//! The options of [`render`](crate::render).

use crate::camera::{Projection, View};

/// How to choose the colour map.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColourMapChoice {
    /// Diverging if the value range contains both signs (beyond a relative round-off of
    /// [`SIGN_NOISE`](crate::SIGN_NOISE) of the largest magnitude), sequential otherwise.
    #[default]
    Auto,
    /// Always the sequential map (viridis).
    Sequential,
    /// Always the diverging map (RdBu reversed), centred at 0.
    Diverging,
}

/// Options of [`render`](crate::render).
///
/// ```
/// use dg_render::{RenderOptions, UpAxis, View};
/// let options = RenderOptions::default()
///     .with_size(640, 480)
///     .with_view(View::new(20.0, 10.0, UpAxis::Y))
///     .with_range(Some((-30.0, 30.0)))
///     .with_title("H");
/// assert_eq!((options.width, options.height), (640, 480));
/// ```
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub struct RenderOptions {
    /// Image width in pixels; default 1024.
    pub width: u32,
    /// Image height in pixels; default 768.
    pub height: u32,
    /// Viewing direction; default [`View::default`].
    pub view: View,
    /// Projection; default [`Projection::default`] (perspective, 30°).
    pub projection: Projection,
    /// Colour map; default [`ColourMapChoice::Auto`].
    pub colour_map: ColourMapChoice,
    /// Value range mapped to the colour map; default `None`: the range of the finite values.
    /// For the diverging map the range is made symmetric, `[−m, m]` with `m = max(|lo|, |hi|)`.
    pub range: Option<(f64, f64)>,
    /// Number of isolines (evenly spaced levels strictly inside the range); default 0, none.
    pub isolines: usize,
    /// Lambert + Blinn shading under a head light; `false` draws the flat colour-mapped value.
    /// Default `true`.
    pub shading: bool,
    /// Whether to draw the colour bar (only when there are values); default `true`.
    pub colour_bar: bool,
    /// Name of the quantity, drawn above the colour bar; default empty.
    pub title: String,
}

impl Default for RenderOptions {
    fn default() -> Self {
        Self {
            width: 1024,
            height: 768,
            view: View::default(),
            projection: Projection::default(),
            colour_map: ColourMapChoice::Auto,
            range: None,
            isolines: 0,
            shading: true,
            colour_bar: true,
            title: String::new(),
        }
    }
}

impl RenderOptions {
    /// Sets the image width in pixels.
    #[must_use]
    pub fn with_width(mut self, width: u32) -> Self {
        self.width = width;
        self
    }

    /// Sets the image height in pixels.
    #[must_use]
    pub fn with_height(mut self, height: u32) -> Self {
        self.height = height;
        self
    }

    /// Sets width and height in pixels.
    #[must_use]
    pub fn with_size(self, width: u32, height: u32) -> Self {
        self.with_width(width).with_height(height)
    }

    /// Sets the viewing direction.
    #[must_use]
    pub fn with_view(mut self, view: View) -> Self {
        self.view = view;
        self
    }

    /// Sets the projection.
    #[must_use]
    pub fn with_projection(mut self, projection: Projection) -> Self {
        self.projection = projection;
        self
    }

    /// Sets how the colour map is chosen.
    #[must_use]
    pub fn with_colour_map(mut self, colour_map: ColourMapChoice) -> Self {
        self.colour_map = colour_map;
        self
    }

    /// Sets the value range of the colour map (`None`: the range of the values).
    #[must_use]
    pub fn with_range(mut self, range: Option<(f64, f64)>) -> Self {
        self.range = range;
        self
    }

    /// Sets the number of isolines.
    #[must_use]
    pub fn with_isolines(mut self, isolines: usize) -> Self {
        self.isolines = isolines;
        self
    }

    /// Turns shading on or off.
    #[must_use]
    pub fn with_shading(mut self, shading: bool) -> Self {
        self.shading = shading;
        self
    }

    /// Turns the colour bar on or off.
    #[must_use]
    pub fn with_colour_bar(mut self, colour_bar: bool) -> Self {
        self.colour_bar = colour_bar;
        self
    }

    /// Sets the title drawn above the colour bar.
    #[must_use]
    pub fn with_title(mut self, title: impl Into<String>) -> Self {
        self.title = title.into();
        self
    }
}
