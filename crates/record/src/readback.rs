//! Reading a finished `.rrd` back with rerun's own decoder, for tests and checks: what each entity
//! holds, in plain Rust types.
//!
//! This goes through `re_log_encoding::DecoderApp::decode_lazy` and `Chunk::from_arrow_msg`, the
//! code the viewer itself uses to load a file, so a test built on it checks the file and not our
//! own idea of it.

use std::collections::{BTreeMap, BTreeSet};
use std::io::BufReader;
use std::path::Path;

use rerun::archetypes::{BarChart, LineStrips3D, Mesh3D, Points3D, Scalars, SeriesLines, TextDocument, Transform3D};
use rerun::external::re_log_encoding::DecoderApp;
use rerun::log::{Chunk, LogMsg};
use rerun::{ComponentDescriptor, StoreKind};

/// What one entity of the recording store holds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DecodedEntity {
    /// Components logged as static.
    pub static_components: BTreeSet<String>,
    /// Components logged on a timeline.
    pub temporal_components: BTreeSet<String>,
    /// Timelines of the temporal rows.
    pub timelines: BTreeSet<String>,
    /// Temporal rows, summed over chunks.
    pub temporal_rows: usize,
    /// Scalars as (time, value), sorted by time: a duration timeline in seconds, a sequence timeline
    /// as its tick.
    pub scalars: Vec<(f64, f64)>,
    /// Translations of Transform3D rows as (time s, xyz).
    pub translations: Vec<(f64, [f32; 3])>,
    /// Quaternions of Transform3D rows as (time s, xyzw).
    pub quaternions: Vec<(f64, [f32; 4])>,
    /// Line strips per row as (time s, number of strips, first strip's points).
    pub strips: Vec<(f64, usize, Vec<[f32; 3]>)>,
    /// Points per row as (time s, positions).
    pub points: Vec<(f64, Vec<[f32; 3]>)>,
    /// Text of a text document.
    pub text: Option<String>,
    /// Bar chart values.
    pub bar_values: Option<Vec<f64>>,
    /// Vertices of a mesh.
    pub mesh_vertices: Vec<[f32; 3]>,
    /// Triangles of a mesh.
    pub mesh_triangles: usize,
    /// Series names (legend).
    pub series_names: Vec<String>,
}

/// A decoded recording.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Decoded {
    /// Application id of the recording store.
    pub application_id: Option<String>,
    /// Entities of the recording store by path (`/heave/twin`).
    pub entities: BTreeMap<String, DecodedEntity>,
    /// Entity paths of the blueprint store (`/viewport`, `/container/..`, `/view/..`).
    pub blueprint_entities: BTreeSet<String>,
    /// View classes found in the blueprint (`3D`, `TimeSeries`, ...).
    pub blueprint_view_classes: Vec<String>,
    /// Whether a blueprint activation command was found.
    pub blueprint_activated: bool,
    /// Number of messages decoded.
    pub messages: usize,
}

impl Decoded {
    /// The entity at `path` (with or without the leading `/`).
    pub fn entity(&self, path: &str) -> Option<&DecodedEntity> {
        let key = if path.starts_with('/') {
            path.to_string()
        } else {
            format!("/{path}")
        };
        self.entities.get(&key)
    }
}

fn ident(d: ComponentDescriptor) -> rerun::ComponentIdentifier {
    d.component
}

/// Time of each row on the chunk's first timeline (duration: seconds; others: raw value).
fn row_times(chunk: &Chunk) -> Vec<f64> {
    let n = chunk.num_rows();
    match chunk.timelines().values().next() {
        None => vec![f64::NAN; n],
        Some(col) => {
            let is_duration = matches!(col.timeline().typ(), rerun::time::TimeType::DurationNs);
            col.times_raw()
                .iter()
                .map(|&t| if is_duration { t as f64 * 1e-9 } else { t as f64 })
                .collect()
        }
    }
}

/// Decodes the file at `path`. Errors (I/O, a truncated file, a chunk that does not decode) are
/// returned as text.
pub fn read_recording(path: &Path) -> Result<Decoded, String> {
    let file = std::fs::File::open(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut out = Decoded::default();
    for msg in DecoderApp::decode_lazy(BufReader::new(file)) {
        let msg = msg.map_err(|e| format!("{}: decoding failed: {e}", path.display()))?;
        out.messages += 1;
        match msg {
            LogMsg::SetStoreInfo(info) => {
                if info.info.store_id.kind() == StoreKind::Recording {
                    out.application_id = Some(info.info.store_id.application_id().to_string());
                }
            }
            LogMsg::BlueprintActivationCommand(_) => out.blueprint_activated = true,
            LogMsg::ArrowMsg(store_id, arrow) => {
                let chunk = Chunk::from_arrow_msg(&arrow).map_err(|e| format!("{}: bad chunk: {e}", path.display()))?;
                if store_id.kind() == StoreKind::Blueprint {
                    out.blueprint_entities.insert(chunk.entity_path().to_string());
                    let class = ident(rerun::external::re_sdk_types::blueprint::archetypes::ViewBlueprint::descriptor_class_identifier());
                    for row in chunk.iter_slices::<String>(class) {
                        out.blueprint_view_classes.extend(row.iter().map(|s| s.to_string()));
                    }
                    continue;
                }
                let entity = out.entities.entry(chunk.entity_path().to_string()).or_default();
                add_chunk(entity, &chunk);
            }
        }
    }
    for e in out.entities.values_mut() {
        e.scalars.sort_by(|a, b| a.0.total_cmp(&b.0));
        e.translations.sort_by(|a, b| a.0.total_cmp(&b.0));
        e.quaternions.sort_by(|a, b| a.0.total_cmp(&b.0));
        e.strips.sort_by(|a, b| a.0.total_cmp(&b.0));
        e.points.sort_by(|a, b| a.0.total_cmp(&b.0));
    }
    Ok(out)
}

fn add_chunk(entity: &mut DecodedEntity, chunk: &Chunk) {
    let components: Vec<String> = chunk.components_identifiers().map(|c| c.to_string()).collect();
    if chunk.is_static() {
        entity.static_components.extend(components);
    } else {
        entity.temporal_components.extend(components);
        entity.temporal_rows += chunk.num_rows();
        entity.timelines.extend(chunk.timelines().keys().map(|t| t.to_string()));
    }
    let times = row_times(chunk);
    for (t, row) in times
        .iter()
        .zip(chunk.iter_slices::<f64>(ident(Scalars::descriptor_scalars())))
    {
        entity.scalars.extend(row.iter().map(|&v| (*t, v)));
    }
    for (t, row) in times
        .iter()
        .zip(chunk.iter_slices::<[f32; 3]>(ident(Transform3D::descriptor_translation())))
    {
        entity.translations.extend(row.iter().map(|&v| (*t, v)));
    }
    for (t, row) in times
        .iter()
        .zip(chunk.iter_slices::<[f32; 4]>(ident(Transform3D::descriptor_quaternion())))
    {
        entity.quaternions.extend(row.iter().map(|&v| (*t, v)));
    }
    for (t, row) in times
        .iter()
        .zip(chunk.iter_component::<rerun::components::LineStrip3D>(ident(LineStrips3D::descriptor_strips())))
    {
        let first = row
            .first()
            .map(|s| s.0.iter().map(|p| p.0).collect())
            .unwrap_or_default();
        entity.strips.push((*t, row.len(), first));
    }
    for (t, row) in times
        .iter()
        .zip(chunk.iter_slices::<[f32; 3]>(ident(Points3D::descriptor_positions())))
    {
        entity.points.push((*t, row.to_vec()));
    }
    for row in chunk.iter_slices::<String>(ident(TextDocument::descriptor_text())) {
        if let Some(s) = row.first() {
            entity.text = Some(s.to_string());
        }
    }
    for row in chunk.iter_slices::<String>(ident(SeriesLines::descriptor_names())) {
        entity.series_names.extend(row.iter().map(|s| s.to_string()));
    }
    for row in chunk.iter_component::<rerun::components::TensorData>(ident(BarChart::descriptor_values())) {
        if let Some(t) = row.first() {
            entity.bar_values = Some(tensor_f64(&t.0));
        }
    }
    for row in chunk.iter_slices::<[f32; 3]>(ident(Mesh3D::descriptor_vertex_positions())) {
        entity.mesh_vertices.extend_from_slice(row);
    }
    for row in chunk.iter_slices::<[u32; 3]>(ident(Mesh3D::descriptor_triangle_indices())) {
        entity.mesh_triangles += row.len();
    }
}

fn tensor_f64(t: &rerun::datatypes::TensorData) -> Vec<f64> {
    use rerun::datatypes::TensorBuffer as B;
    match &t.buffer {
        B::F64(b) => b.to_vec(),
        B::F32(b) => b.iter().map(|&x| x as f64).collect(),
        _ => Vec::new(),
    }
}
