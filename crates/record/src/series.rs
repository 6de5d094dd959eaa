//! Which model produced a trace: the analytic model, the twin, the unilateral twin, the printed
//! eq. (7) variant, and for multi-case scenarios the case. Reports and recordings name a series by
//! [`Series::label`] (`twin`, `twin_bump-front-right`), but no crate parses such a label back: the
//! typed [`Series`] travels with the data.

/// A model of the machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Model {
    /// The analytic 3-DOF model (eq. 2-8), exact response: the reference of every comparison.
    Analytic,
    /// The rapier twin with linear (bilateral) tires.
    Twin,
    /// The rapier twin whose tires push only (a wheel can leave the road).
    Unilateral,
    /// The analytic model with the paper's printed eq. (6)-(7) coefficients.
    PrintedEq7,
}

impl Model {
    /// Every model.
    pub const ALL: [Model; 4] = [Model::Analytic, Model::Twin, Model::Unilateral, Model::PrintedEq7];

    /// The series name: `analytic`, `twin`, `unilateral`, `printed_eq7`.
    pub fn name(self) -> &'static str {
        match self {
            Model::Analytic => "analytic",
            Model::Twin => "twin",
            Model::Unilateral => "unilateral",
            Model::PrintedEq7 => "printed_eq7",
        }
    }

    /// Whether this is the reference the other models are measured against.
    pub fn is_reference(self) -> bool {
        self == Model::Analytic
    }
}

impl std::fmt::Display for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One model's series, with the case of a multi-case scenario.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Series {
    /// The model.
    pub model: Model,
    /// The case (sibling scenario of a multi-case scenario), if any.
    pub case: Option<String>,
}

impl Series {
    /// A single-case series.
    pub fn of(model: Model) -> Series {
        Series { model, case: None }
    }

    /// A series of a case (`None`: single case).
    pub fn with_case(model: Model, case: Option<&str>) -> Series {
        Series {
            model,
            case: case.map(str::to_string),
        }
    }

    /// The name in reports and entity paths: `twin`, or `twin_<case>` for a case.
    pub fn label(&self) -> String {
        match &self.case {
            Some(c) => format!("{}_{c}", self.model.name()),
            None => self.model.name().to_string(),
        }
    }
}

impl std::fmt::Display for Series {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What a label is for: it names a series in reports and as an entity path segment, so no two
    /// series of a recording (every model, single case or of any case) may share one, none may hold
    /// a path separator or a blank, each names its model first, and `Display` prints it.
    #[test]
    fn labels_name_each_series_apart_as_an_entity_segment() {
        let cases = [None, Some("bump-front-right"), Some("forced-sine"), Some("a")];
        let series: Vec<Series> = Model::ALL
            .iter()
            .flat_map(|&m| cases.iter().map(move |c| Series::with_case(m, *c)))
            .collect();
        let labels: Vec<String> = series.iter().map(Series::label).collect();
        for (i, (s, l)) in series.iter().zip(&labels).enumerate() {
            assert!(
                !l.is_empty() && !l.contains('/') && !l.contains(' '),
                "`{l}`: not one entity segment"
            );
            assert!(l.starts_with(s.model.name()), "`{l}` does not name {}", s.model);
            if let Some(c) = &s.case {
                assert!(
                    l.ends_with(c.as_str()) && l.len() > s.model.name().len() + c.len(),
                    "`{l}`"
                );
            }
            assert_eq!(s.to_string(), *l);
            for (other, m) in series.iter().zip(&labels).skip(i + 1) {
                assert_ne!(l, m, "{s:?} and {other:?} share a label");
            }
        }
        // A single-case series is named by its model alone (the names the reports print).
        assert_eq!(Series::of(Model::Twin).label(), Model::Twin.name());
        assert!(Model::Analytic.is_reference() && !Model::Twin.is_reference());
        assert_eq!(Model::ALL.iter().filter(|m| m.is_reference()).count(), 1);
    }
}
