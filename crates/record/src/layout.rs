//! The blueprint stored in each file, so that it opens on a layout that explains itself: the 3-D
//! scene beside the time series of the scenario's quantity of interest, the report below the scene.

use rerun::blueprint::components::PanelState;
use rerun::blueprint::{
    BarChartView, Blueprint, BlueprintPanel, ContainerLike, Horizontal, SelectionPanel, Tabs, TextDocumentView,
    TimePanel, TimeSeriesView, Vertical,
};
use ridecheck_machine::Wheel;

use crate::RecordingContent;
use crate::write::{BODY_QUANTITIES, TIMELINE, TIRE_QUANTITIES, sweep_timeline};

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

fn series_view(title: &str, origin: &str) -> ContainerLike {
    TimeSeriesView::new(title).with_origin(origin).into()
}

/// Builds the layout for `content`.
pub fn blueprint(content: &RecordingContent) -> Blueprint {
    let has_runs = !content.runs.is_empty();
    let has_errors = (0..content.runs.len()).any(|i| crate::write::reference_of(&content.runs, i).is_some());
    let (focus_path, focus_title) = focus_series(content.focus);

    // Left: the 3-D scene above the documents.
    let docs = Tabs::new([
        TextDocumentView::new("report").with_origin("/report").into(),
        TextDocumentView::new("how to read").with_origin("/legend").into(),
        TextDocumentView::new("machine").with_origin("/machine").into(),
    ]);
    let mut left: Vec<ContainerLike> = Vec::new();
    if has_runs || content.heightfield.is_some() {
        left.push(
            rerun::blueprint::Spatial3DView::new("3-D scene (z up): twin solid, analytic see-through")
                .with_origin("/world")
                .into(),
        );
    }
    left.push(docs.into());
    let left_shares: Vec<f32> = if left.len() == 2 { vec![3.0, 2.0] } else { vec![1.0] };

    // Right: the focus, its error, then the rest in tabs; bars and sweeps first when there are any.
    let mut right: Vec<ContainerLike> = Vec::new();
    let mut right_shares: Vec<f32> = Vec::new();
    for bars in &content.bars {
        right.push(
            BarChartView::new(format!("{} ({}: x = 0, 1, ...)", bars.name, bars.categories.join(", ")))
                .with_origin(format!("/bars/{}", bars.name))
                .into(),
        );
        right_shares.push(2.0);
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
        right.push(series_view(
            &format!("{focus_title}: all models"),
            &format!("/{focus_path}"),
        ));
        right_shares.push(2.0);
        if has_errors && !focus_path.starts_with("tires/") {
            right.push(series_view(
                &format!("error of {focus_title}: model - reference"),
                &format!("/error/{focus_path}"),
            ));
            right_shares.push(1.2);
        }
        let mut tabs: Vec<ContainerLike> = Vec::new();
        for q in &BODY_QUANTITIES {
            if q.path != focus_path {
                tabs.push(series_view(q.title, &format!("/{}", q.path)));
            }
        }
        for w in Wheel::ALL {
            let views: Vec<ContainerLike> = TIRE_QUANTITIES
                .iter()
                .map(|(leaf, title, _)| {
                    series_view(
                        &format!("{}: {title}", w.name()),
                        &format!("/tires/{}/{leaf}", w.name()),
                    )
                })
                .collect();
            tabs.push(Vertical::new(views).with_name(format!("tires {}", w.name())).into());
        }
        if has_errors {
            let views: Vec<ContainerLike> = BODY_QUANTITIES
                .iter()
                .map(|q| series_view(&format!("error of {}", q.title), &format!("/error/{}", q.path)))
                .collect();
            tabs.push(Vertical::new(views).with_name("errors").into());
        }
        right.push(Tabs::new(tabs).into());
        right_shares.push(1.5);
    }
    if right.is_empty() {
        right.push(TextDocumentView::new("report").with_origin("/report").into());
        right_shares.push(1.0);
    }

    let root = Horizontal::new([
        Vertical::new(left).with_row_shares(left_shares).into(),
        Vertical::new(right).with_row_shares(right_shares).into(),
    ])
    .with_column_shares([1.0, 1.0]);

    let timeline = if has_runs {
        TIMELINE.to_string()
    } else if let Some(sweep) = content.sweeps.first() {
        sweep_timeline(sweep).0
    } else {
        TIMELINE.to_string()
    };
    // The side panels (sources, blueprint tree, selection) are collapsed so the views get the
    // window; the time panel stays as its compact bar with the play controls and the time cursor.
    Blueprint::new(root)
        .with_auto_views(false)
        .with_blueprint_panel(BlueprintPanel::new().with_state(PanelState::Collapsed))
        .with_selection_panel(SelectionPanel::new().with_state(PanelState::Collapsed))
        .with_time_panel(
            TimePanel::new()
                .with_timeline(timeline)
                .with_state(PanelState::Collapsed),
        )
}
