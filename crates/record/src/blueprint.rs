//! The layout sent as rerun blueprint messages stored in the same file and activated.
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
    ContainerBlueprint, EyeControls3D, PanelBlueprint, PlotLegend, TimePanelBlueprint, ViewBlueprint, ViewContents,
    ViewportBlueprint, VisualBounds2D,
};
use rerun::external::re_sdk_types::blueprint::components as bpc;

use crate::RecordError;
use crate::view_tree::{Contents, Legend, Node};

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
    RecordError::rerun("blueprint", e)
}

/// The query expressions of a view's contents: `$origin/**`, or `+ <path>` per entity.
pub fn query_expressions(contents: &Contents) -> Vec<String> {
    match contents {
        Contents::Subtree => vec!["$origin/**".to_string()],
        Contents::Entities(paths) => paths.iter().map(|p| format!("+ {p}")).collect(),
    }
}

/// Logs `node` into the blueprint stream; returns its blueprint path.
fn log_node(bp: &RecordingStream, node: &Node, ids: &mut Ids) -> Result<String, RecordError> {
    match node {
        Node::View {
            class,
            name,
            origin,
            contents,
            eye,
            legend,
            bounds,
        } => {
            let path = format!("view/{}", ids.next());
            bp.log(
                format!("{path}/ViewContents"),
                &ViewContents::new(
                    query_expressions(contents)
                        .into_iter()
                        .map(|q| bpc::QueryExpression(q.into())),
                ),
            )
            .map_err(rerun_err)?;
            bp.log(
                path.as_str(),
                &ViewBlueprint::new(bpc::ViewClass((*class).into()))
                    .with_display_name(name.as_str())
                    .with_space_origin(origin.as_str()),
            )
            .map_err(rerun_err)?;
            let plot_legend = match legend {
                Legend::Default => None,
                Legend::Corner(corner) => Some(PlotLegend::new().with_corner(*corner)),
                Legend::Hidden => Some(PlotLegend::new().with_visible(false)),
            };
            if let Some(plot_legend) = plot_legend {
                bp.log(format!("{path}/PlotLegend"), &plot_legend).map_err(rerun_err)?;
            }
            if let Some([x0, x1, y0, y1]) = bounds {
                bp.log(
                    format!("{path}/VisualBounds2D"),
                    &VisualBounds2D::new(rerun::datatypes::Range2D {
                        x_range: rerun::datatypes::Range1D([*x0, *x1]),
                        y_range: rerun::datatypes::Range1D([*y0, *y1]),
                    }),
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

/// Sends the layout `root` (of the scenario `scenario`, opening on `timeline`) through `rec` and
/// activates it.
///
/// The side panels (sources, blueprint tree, selection) are collapsed so that the views get the
/// window; the time panel stays as its compact bar with the play controls and the time cursor.
pub fn send_layout(rec: &RecordingStream, scenario: &str, root: &Node, timeline: &str) -> Result<(), RecordError> {
    let app_id = rec
        .store_info()
        .map(|info| info.application_id().clone())
        .ok_or_else(|| rerun_err("the recording stream has no store info"))?;
    let (bp, storage) = rerun::RecordingStreamBuilder::new(app_id)
        .enabled(true)
        .recording_id(RecordingId::random())
        .blueprint()
        .memory()
        .map_err(rerun_err)?;
    // The viewer reads blueprint data on the `blueprint` timeline.
    bp.set_time_sequence("blueprint", 0);
    let mut ids = Ids::new(scenario);
    let root_path = log_node(&bp, root, &mut ids)?;
    let root_id = root_path.trim_start_matches("container/");
    let root_uuid: rerun::external::re_sdk_types::datatypes::Uuid =
        parse_uuid(root_id).ok_or_else(|| rerun_err(format!("bad container id {root_id}")))?;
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
            .with_timeline(bpc::TimelineName(timeline.into()))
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
        .ok_or_else(|| rerun_err("no store info was recorded"))?;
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
}
