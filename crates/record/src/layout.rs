//! The blueprint stored in each file, so that it opens on a layout that explains itself: the 3-D
//! scene beside the time series of the scenario's quantity of interest, the report below the scene.
//!
//! The blueprint is written with rerun's blueprint archetypes directly rather than through
//! `rerun::blueprint::Blueprint`: that builder records into an internal stream that it does not
//! enable explicitly, so with `RERUN=off` in the environment it gets no messages and panics
//! ("Blueprint should have at least one SetStoreInfo message"); it also cannot set a view's camera.
//! The messages are the same (`/viewport`, `/container/<id>`, `/view/<id>`, panels), sent with
//! [`rerun::RecordingStream::send_blueprint`] and activated.

use rerun::RecordingStream;
use rerun::blueprint::components::{ContainerKind, PanelState};
use rerun::external::re_log_types::{BlueprintActivationCommand, LogMsg, RecordingId};
use rerun::external::re_sdk_types::blueprint::archetypes::{
    ContainerBlueprint, EyeControls3D, PanelBlueprint, TimeAxis, TimePanelBlueprint, ViewBlueprint, ViewContents,
    ViewportBlueprint,
};
use rerun::external::re_sdk_types::blueprint::components as bpc;
use ridecheck_machine::Wheel;

use crate::write::{BODY_QUANTITIES, TIMELINE, TIRE_QUANTITIES, reference_of, sweep_timeline};
use crate::{RecordError, RecordingContent};

/// The time series shown next to the 3-D view for a `focus`: (entity root, title). `heave`,
/// `pitch`, `roll`, `accel` name a body quantity; a wheel name (`front_right`) its total force;
/// anything else falls back to heave.
pub fn focus_series(focus: &str) -> (String, String) {
    let f = focus.to_ascii_lowercase();
    let body = match f.as_str() {
        "acceleration" | "vertical_acceleration" | "accel_m_s2" | "zdd" => Some("accel"),
        "z" => Some("heave"),
        "th1" => Some("pitch"),
        "th2" => Some("roll"),
        other => BODY_QUANTITIES.iter().find(|q| q.path == other).map(|q| q.path),
    };
    if let Some(path) = body {
        let q = BODY_QUANTITIES.iter().find(|q| q.path == path).expect("known quantity");
        return (q.path.to_string(), q.title.to_string());
    }
    if let Some(w) = Wheel::ALL.iter().find(|w| w.name() == f) {
        let (leaf, title, _) = TIRE_QUANTITIES[2];
        return (format!("tires/{}/{leaf}", w.name()), format!("{}: {title}", w.name()));
    }
    let q = &BODY_QUANTITIES[0];
    (q.path.to_string(), q.title.to_string())
}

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
    let has_errors = (0..content.runs.len()).any(|i| reference_of(&content.runs, i).is_some());
    let (focus_path, focus_title) = focus_series(content.focus);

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
        right.push(series_view(
            &format!("{} against {} (timeline {timeline})", sweep.quantity, sweep.parameter),
            &format!("/sweeps/{}", sweep.name),
        ));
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
        if has_errors && !focus_path.starts_with("tires/") && !compact {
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
                .map(|(leaf, title, _)| {
                    series_view(
                        &format!("{}: {title}", w.name()),
                        &format!("/tires/{}/{leaf}", w.name()),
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

/// Ids of containers and views: UUID-shaped (the viewer reads `/view/<uuid>`), derived from the
/// scenario name and a counter so that a file is reproducible.
struct Ids {
    seed: u64,
    next: u64,
}

impl Ids {
    fn new(scenario: &str) -> Ids {
        // FNV-1a of the scenario name.
        let seed = scenario.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
        });
        Ids { seed, next: 0 }
    }

    fn next(&mut self) -> String {
        self.next += 1;
        // splitmix64 of seed + counter, twice, formatted as a version-4 UUID.
        let mix = |mut z: u64| {
            z = z.wrapping_add(0x9e37_79b9_7f4a_7c15);
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        let a = mix(self.seed ^ self.next);
        let b = mix(a ^ self.next.rotate_left(32));
        format!(
            "{:08x}-{:04x}-4{:03x}-{:04x}-{:012x}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0x0fff,
            0x8000 | (b >> 48) & 0x3fff,
            b & 0xffff_ffff_ffff
        )
    }
}

fn rerun_err(e: impl std::fmt::Display) -> RecordError {
    RecordError::Rerun(format!("blueprint: {e}"))
}

/// Logs `node` into the blueprint stream; returns its blueprint path.
fn log_node(bp: &RecordingStream, node: &Node, ids: &mut Ids) -> Result<String, RecordError> {
    match node {
        Node::View {
            class,
            name,
            origin,
            eye,
        } => {
            let path = format!("view/{}", ids.next());
            bp.log(
                format!("{path}/ViewContents"),
                &ViewContents::new([bpc::QueryExpression("$origin/**".into())]),
            )
            .map_err(rerun_err)?;
            bp.log(
                path.as_str(),
                &ViewBlueprint::new(bpc::ViewClass((*class).into()))
                    .with_display_name(name.as_str())
                    .with_space_origin(origin.as_str()),
            )
            .map_err(rerun_err)?;
            if *class == "TimeSeries" && origin.starts_with("/sweeps/") {
                // The whole range of the parameter, not a window around the time cursor (the
                // default on a sequence timeline; on `sim_time` the default is the whole run).
                let whole = rerun::datatypes::TimeRange {
                    start: rerun::datatypes::TimeRangeBoundary::Infinite,
                    end: rerun::datatypes::TimeRangeBoundary::Infinite,
                };
                bp.log(
                    format!("{path}/TimeAxis"),
                    &TimeAxis::new().with_view_range(bpc::TimeRange(whole)),
                )
                .map_err(rerun_err)?;
            }
            if let Some(eye) = eye {
                bp.log(
                    format!("{path}/EyeControls3D"),
                    &EyeControls3D::new()
                        .with_kind(bpc::Eye3DKind::Orbital)
                        .with_position(eye.position_m)
                        .with_look_target(eye.look_target_m),
                )
                .map_err(rerun_err)?;
            }
            Ok(path)
        }
        Node::Container {
            kind,
            name,
            children,
            shares,
        } => {
            let path = format!("container/{}", ids.next());
            let mut child_paths = Vec::with_capacity(children.len());
            for child in children {
                child_paths.push(log_node(bp, child, ids)?);
            }
            let mut arch = ContainerBlueprint::new(*kind)
                .with_contents(child_paths.iter().map(|p| bpc::IncludedContent(p.as_str().into())));
            if let Some(name) = name {
                arch = arch.with_display_name(name.as_str());
            }
            if !shares.is_empty() {
                match kind {
                    ContainerKind::Horizontal => {
                        arch = arch.with_col_shares(shares.iter().map(|&s| bpc::ColumnShare(s.into())));
                    }
                    ContainerKind::Vertical => {
                        arch = arch.with_row_shares(shares.iter().map(|&s| bpc::RowShare(s.into())));
                    }
                    _ => {}
                }
            }
            bp.log(path.as_str(), &arch).map_err(rerun_err)?;
            Ok(path)
        }
    }
}

/// Sends the layout of `content` through `rec` and activates it.
///
/// The side panels (sources, blueprint tree, selection) are collapsed so that the views get the
/// window; the time panel stays as its compact bar with the play controls and the time cursor.
pub fn send_blueprint(rec: &RecordingStream, content: &RecordingContent) -> Result<(), RecordError> {
    let (root, timeline) = layout(content);
    let app_id = rec
        .store_info()
        .map(|info| info.application_id().clone())
        .ok_or_else(|| RecordError::Rerun("the recording stream has no store info".to_string()))?;
    let (bp, storage) = rerun::RecordingStreamBuilder::new(app_id)
        .enabled(true)
        .recording_id(RecordingId::random())
        .blueprint()
        .memory()
        .map_err(rerun_err)?;
    // The viewer reads blueprint data on the `blueprint` timeline.
    bp.set_time_sequence("blueprint", 0);
    let mut ids = Ids::new(content.scenario);
    let root_path = log_node(&bp, &root, &mut ids)?;
    let root_id = root_path.trim_start_matches("container/");
    let root_uuid: rerun::external::re_sdk_types::datatypes::Uuid =
        parse_uuid(root_id).ok_or_else(|| RecordError::Rerun(format!("blueprint: bad container id {root_id}")))?;
    bp.log(
        "viewport",
        &ViewportBlueprint::new()
            .with_root_container(bpc::RootContainer(root_uuid))
            .with_auto_layout(false)
            .with_auto_views(false),
    )
    .map_err(rerun_err)?;
    bp.log(
        "blueprint_panel",
        &PanelBlueprint::new().with_state(PanelState::Collapsed),
    )
    .map_err(rerun_err)?;
    bp.log(
        "selection_panel",
        &PanelBlueprint::new().with_state(PanelState::Collapsed),
    )
    .map_err(rerun_err)?;
    bp.log(
        "time_panel",
        &TimePanelBlueprint::new()
            .with_state(PanelState::Collapsed)
            .with_timeline(bpc::TimelineName(timeline.as_str().into()))
            // Following: the time cursor opens at the end of the run (not playing from zero, where
            // every body is at rest and they all coincide).
            .with_play_state(bpc::PlayState::Following),
    )
    .map_err(rerun_err)?;
    bp.flush_blocking().map_err(rerun_err)?;
    let msgs = storage.take();
    let blueprint_id = msgs
        .iter()
        .find_map(|m| match m {
            LogMsg::SetStoreInfo(info) => Some(info.info.store_id.clone()),
            _ => None,
        })
        .ok_or_else(|| RecordError::Rerun("blueprint: no store info was recorded".to_string()))?;
    rec.send_blueprint(
        msgs,
        BlueprintActivationCommand {
            blueprint_id,
            make_active: true,
            make_default: true,
        },
    );
    Ok(())
}

/// Parses `8-4-4-4-12` hex into rerun's UUID datatype.
fn parse_uuid(s: &str) -> Option<rerun::external::re_sdk_types::datatypes::Uuid> {
    let hex: String = s.chars().filter(|c| *c != '-').collect();
    if hex.len() != 32 {
        return None;
    }
    let mut bytes = [0u8; 16];
    for (i, b) in bytes.iter_mut().enumerate() {
        *b = u8::from_str_radix(&hex[2 * i..2 * i + 2], 16).ok()?;
    }
    Some(rerun::external::re_sdk_types::datatypes::Uuid { bytes })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_uuid_shaped_distinct_and_parse() {
        let mut ids = Ids::new("bump-front-right");
        let a = ids.next();
        let b = ids.next();
        assert_ne!(a, b);
        assert_eq!(a.len(), 36);
        assert_eq!(&a[14..15], "4");
        assert!(parse_uuid(&a).is_some());
    }

    #[test]
    fn focus_names_map_to_series() {
        assert_eq!(focus_series("accel").0, "accel");
        assert_eq!(focus_series("roll").0, "roll");
        assert_eq!(focus_series("front_left").0, "tires/front_left/force");
        assert_eq!(focus_series("unknown").0, "heave");
    }
}
