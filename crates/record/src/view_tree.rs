//! The tree of views a recording opens on, as plain data: containers of views ([`Node`]), what
//! each view shows ([`Contents`]) and where a plot's legend goes ([`Legend`]). [`crate::layout`]
//! builds the tree, [`crate::legend`] places the legends in it, [`crate::blueprint`] sends it.

use rerun::blueprint::components::{ContainerKind, Corner2D};

use crate::camera::Eye;

/// A node of the layout: a container of nodes or a view.
#[derive(Debug, Clone, PartialEq)]
pub enum Node {
    /// Horizontal, vertical or tabs.
    Container {
        /// Kind of container.
        kind: ContainerKind,
        /// Name shown on its tab, if any.
        name: Option<String>,
        /// Children, in order.
        children: Vec<Node>,
        /// Relative sizes of the children (columns of a horizontal, rows of a vertical).
        shares: Vec<f32>,
    },
    /// A view of one class (`3D`, `TimeSeries`, `TextDocument`, `BarChart`).
    View {
        /// View class identifier.
        class: &'static str,
        /// Title.
        name: String,
        /// Space origin (entity path).
        origin: String,
        /// The entities it shows.
        contents: Contents,
        /// For a 3-D view: the camera (eye position, look target, tracked entity).
        eye: Option<Eye>,
        /// For a plot: where its legend goes.
        legend: Legend,
        /// For a 2-D view: its visual bounds `[x0, x1, y0, y1]` (the spectra's drawings, in points).
        bounds: Option<[f64; 4]>,
    },
}

/// The entities a view shows.
#[derive(Debug, Clone, PartialEq)]
pub enum Contents {
    /// Its origin and everything below it (`$origin/**`).
    Subtree,
    /// Exactly these entities (paths from the root, `/heave/twin`).
    Entities(Vec<String>),
}

impl Contents {
    /// Whether a view of origin `origin` with these contents shows the entity at `path`.
    pub fn includes(&self, origin: &str, path: &str) -> bool {
        match self {
            Contents::Subtree => {
                let origin = origin.trim_end_matches('/');
                path == origin || path.strip_prefix(origin).is_some_and(|rest| rest.starts_with('/'))
            }
            Contents::Entities(paths) => paths.iter().any(|p| p == path),
        }
    }
}

/// Where a plot's legend goes ([`crate::legend`] finds the corner).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Legend {
    /// The viewer's default (views that are not plots).
    Default,
    /// In this corner of the plot, which its data leave free.
    Corner(Corner2D),
    /// None: the data fill every corner (the title says how to read the plot).
    Hidden,
}

impl Legend {
    /// The legend of a plot whose data leave `corner` free (`None`: no corner is free).
    pub fn at(corner: Option<Corner2D>) -> Legend {
        corner.map_or(Legend::Hidden, Legend::Corner)
    }
}
