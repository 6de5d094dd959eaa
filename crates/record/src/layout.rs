//! The layout each file opens on, as a tree of containers and views: the 3-D scene above the
//! documents on the left; on the right bars and sweeps, the scenario's quantity of interest (its
//! `focus`) and its error, then every other series in tabs. [`crate::blueprint`] sends the tree.

use rerun::blueprint::components::ContainerKind;
use ridecheck_machine::Wheel;

use crate::RecordingContent;
use crate::charts::sweep_timeline;
use crate::timeseries::{BODY_QUANTITIES, BodyQuantity, TIMELINE, TIRE_QUANTITIES};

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
        /// For a 3-D view: the camera (eye position, look target, tracked entity).
        eye: Option<Eye>,
        /// For a time series view: show the whole range of the timeline, not the viewer's default
        /// (on a sequence timeline, a window around the time cursor; on `sim_time`, the whole run).
        whole_range: bool,
    },
}

/// The camera of a 3-D view: a fixed eye and the point it looks at (world, m).
///
/// Fixed rather than following the chassis: the viewer's entity tracking (0.36) puts the eye a
/// body length from the box, too close to see the road, so the eye frames the whole path instead.
#[derive(Debug, Clone, PartialEq)]
pub struct Eye {
    /// Eye position, world m.
    pub position_m: [f32; 3],
    /// Point looked at, world m.
    pub look_target_m: [f32; 3],
}

/// Direction from the looked-at point to the eye: behind, on the right and above the machine
/// (the side of the right-track bumps), a drawing choice.
const EYE_DIRECTION: [f64; 3] = [-0.55, -0.65, 0.45];
/// Shortest eye distance, m: shows the whole machine (wheelbase 4 m) and the road around it.
const MIN_EYE_DISTANCE_M: f64 = 9.0;
/// Eye distance per metre of path travelled, so that a long run stays in view.
const EYE_DISTANCE_PER_PATH_M: f64 = 0.9;

/// The eye that frames the chassis path of `content`'s first run from behind on the right.
fn eye_for(content: &RecordingContent) -> Option<Eye> {
    let run = content
        .runs
        .iter()
        .find(|r| r.scene.is_some())
        .or(content.runs.first())?;
    let t = &run.trace.t_s;
    let (t0, t1) = (*t.first()?, *t.last()?);
    let v = content.machine.speed_m_s;
    let (x0, x1) = (v * t0, v * t1);
    let target = [0.5 * (x0 + x1), 0.0, 0.5 * ridecheck_machine::RIDE_HEIGHT_M];
    let distance = MIN_EYE_DISTANCE_M.max(EYE_DISTANCE_PER_PATH_M * (x1 - x0) + content.machine.wheelbase_m());
    let norm = EYE_DIRECTION.iter().map(|c| c * c).sum::<f64>().sqrt();
    let position = [0, 1, 2].map(|k| (target[k] + distance * EYE_DIRECTION[k] / norm) as f32);
    Some(Eye {
        position_m: position,
        look_target_m: target.map(|c| c as f32),
    })
}

fn view(class: &'static str, name: impl Into<String>, origin: impl Into<String>) -> Node {
    Node::View {
        class,
        name: name.into(),
        origin: origin.into(),
        eye: None,
        whole_range: false,
    }
}

fn container(kind: ContainerKind, name: Option<String>, children: Vec<Node>, shares: Vec<f32>) -> Node {
    Node::Container {
        kind,
        name,
        children,
        shares,
    }
}

fn series_view(title: &str, origin: &str) -> Node {
    view("TimeSeries", title, origin)
}

/// The layout of `content`, and the timeline the time panel starts on.
pub fn layout(content: &RecordingContent) -> (Node, String) {
    let has_runs = !content.runs.is_empty();
    let has_errors = content.has_errors();
    let focus = BodyQuantity::of(content.focus);
    let (focus_path, focus_title) = (focus.path, focus.title);

    // Left: the 3-D scene above the documents.
    let docs = container(
        ContainerKind::Tabs,
        None,
        vec![
            view("TextDocument", "report", "/report"),
            view("TextDocument", "how to read", "/legend"),
            view("TextDocument", "machine", "/machine"),
        ],
        Vec::new(),
    );
    let mut left = Vec::new();
    if has_runs || content.heightfield.is_some() {
        let eye = eye_for(content);
        left.push(Node::View {
            class: "3D",
            name: "3-D scene (z up): twins solid, analytic see-through".to_string(),
            origin: "/world".to_string(),
            eye,
            whole_range: false,
        });
    }
    left.push(docs);
    let left_shares = if left.len() == 2 { vec![3.0, 2.0] } else { vec![1.0] };

    // Right: bars and sweeps, then the focus and its error, then the rest in tabs.
    let mut right = Vec::new();
    let mut right_shares = Vec::new();
    for bars in &content.bars {
        right.push(view(
            "BarChart",
            format!("{} ({} at x = 0, 1, ...)", bars.name, bars.categories.join(", ")),
            format!("/bars/{}", bars.name),
        ));
        right_shares.push(2.0);
        right.push(view(
            "TextDocument",
            format!("{} (table)", bars.name),
            format!("/tables/{}", bars.name),
        ));
        right_shares.push(1.0);
    }
    for sweep in &content.sweeps {
        let (timeline, _) = sweep_timeline(sweep);
        right.push(Node::View {
            class: "TimeSeries",
            name: format!("{} against {} (timeline {timeline})", sweep.quantity, sweep.parameter),
            origin: format!("/sweeps/{}", sweep.name()),
            eye: None,
            // The parameter's whole range: all points of the curve.
            whole_range: true,
        });
        right_shares.push(2.0);
    }
    if has_runs {
        let mut tabs = Vec::new();
        // A sweep scenario opens on its parameter timeline, where time series are empty: its time
        // histories then go to the tabs (titled with their timeline) instead of a row of their own.
        let sweeping = !content.sweeps.is_empty();
        let focus = series_view(
            &format!(
                "{focus_title}: all models{}",
                if sweeping { " (timeline sim_time)" } else { "" }
            ),
            &format!("/{focus_path}"),
        );
        if sweeping {
            tabs.push(focus);
        } else {
            right.push(focus);
            right_shares.push(2.0);
        }
        let compact = !content.bars.is_empty() || sweeping;
        if has_errors && !compact {
            right.push(series_view(
                &format!("error of {focus_title}: model - analytic"),
                &format!("/error/{focus_path}"),
            ));
            right_shares.push(1.2);
        }
        for q in &BODY_QUANTITIES {
            if q.path != focus_path {
                tabs.push(series_view(q.title, &format!("/{}", q.path)));
            }
        }
        for w in Wheel::ALL {
            let views = TIRE_QUANTITIES
                .iter()
                .map(|q| {
                    series_view(
                        &format!("{}: {}", w.name(), q.title),
                        &format!("/tires/{}/{}", w.name(), q.leaf),
                    )
                })
                .collect();
            tabs.push(container(
                ContainerKind::Vertical,
                Some(format!("tires {}", w.name())),
                views,
                Vec::new(),
            ));
        }
        if has_errors {
            let views = BODY_QUANTITIES
                .iter()
                .map(|q| series_view(&format!("error of {}", q.title), &format!("/error/{}", q.path)))
                .collect();
            tabs.push(container(
                ContainerKind::Vertical,
                Some("errors".to_string()),
                views,
                Vec::new(),
            ));
        }
        right.push(container(ContainerKind::Tabs, None, tabs, Vec::new()));
        right_shares.push(1.5);
    }
    if right.is_empty() {
        right.push(view("TextDocument", "report", "/report"));
        right_shares.push(1.0);
    }
    let root = container(
        ContainerKind::Horizontal,
        None,
        vec![
            container(ContainerKind::Vertical, None, left, left_shares),
            container(ContainerKind::Vertical, None, right, right_shares),
        ],
        vec![1.0, 1.0],
    );
    // Sweeps are the point of a sweep scenario: it opens on the parameter's timeline.
    let timeline = match content.sweeps.first() {
        Some(sweep) => sweep_timeline(sweep).0,
        None => TIMELINE.to_string(),
    };
    (root, timeline)
}
