//! A flexure given by its section and material instead of EI: the bending stiffness
//! EI = E w t³/12 and the bending stress σ = M c / I with c = t/2 (Euler–Bernoulli), and the
//! rule that turns a flexure's `ei` / `section` / `material` input into one or the other.

use crate::error::FlexlabError;
use crate::flexure::material::Material;
use crate::flexure::section::Section;

/// A rectangular strip of a material: what the bending stress and safety factor need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Strip {
    /// The cross-section.
    pub section: Section,
    /// The material.
    pub material: Material,
}

impl Strip {
    /// Bending stiffness EI = E w t³/12 (force × length²).
    pub fn ei(&self) -> f64 {
        self.material.e() * self.section.second_moment()
    }

    /// Outer-fibre bending stress magnitude |M| c / I under moment `moment`.
    pub fn bending_stress(&self, moment: f64) -> f64 {
        self.section.bending_stress(moment)
    }

    /// Safety factor against yield, σ_yield / `max_stress` (infinite at zero stress), or
    /// `None` when the material gives no yield stress.
    pub fn safety_factor(&self, max_stress: f64) -> Option<f64> {
        self.material.yield_stress().map(|y| y / max_stress)
    }
}

/// A flexure's stiffness input as given: `ei` alone, or `section` = (width, thickness) with
/// `material` = (E, yield, density).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StiffnessInput {
    /// Bending stiffness EI.
    pub ei: Option<f64>,
    /// Section (width, thickness).
    pub section: Option<[f64; 2]>,
    /// Material (E, yield, density).
    pub material: Option<(f64, Option<f64>, Option<f64>)>,
}

impl StiffnessInput {
    /// EI and, when the flexure was given by section and material, its [`Strip`]. Exactly one
    /// of `ei` and `section` + `material` must be given; errors name the field relative to
    /// the flexure (`ei`, `section`, `material`, `section.width`, `material.E`, ...).
    ///
    /// ```
    /// use flexlab::flexure::strip::StiffnessInput;
    /// let by_section = StiffnessInput {
    ///     section: Some([0.030, 0.4e-3]),
    ///     material: Some((193e9, None, None)),
    ///     ..Default::default()
    /// };
    /// let (ei, strip) = by_section.resolve().unwrap();
    /// assert!((ei - 193e9 * 1.6e-13).abs() < 1e-12 && strip.is_some());
    /// let both = StiffnessInput { ei: Some(1.0), ..by_section };
    /// assert!(both.resolve().is_err());
    /// ```
    pub fn resolve(&self) -> Result<(f64, Option<Strip>), FlexlabError> {
        let prefix = |p: &str, e: FlexlabError| match e {
            FlexlabError::Invalid { field, reason } => {
                FlexlabError::invalid(format!("{p}.{field}"), reason)
            }
        };
        match (self.ei, self.section, self.material) {
            (Some(ei), None, None) => Ok((ei, None)),
            (Some(_), Some(_), _) => Err(FlexlabError::invalid(
                "section",
                "give either `ei` or `section` with `material`, not both",
            )),
            (Some(_), None, Some(_)) => Err(FlexlabError::invalid(
                "material",
                "give either `ei` or `section` with `material`, not both",
            )),
            (None, Some(_), None) => Err(FlexlabError::invalid(
                "material",
                "a `section` needs a `material` (E at least) for EI = E w t³/12",
            )),
            (None, None, Some(_)) => Err(FlexlabError::invalid(
                "section",
                "a `material` needs a `section` {width, thickness} for EI = E w t³/12",
            )),
            (None, None, None) => Err(FlexlabError::invalid(
                "ei",
                "give the bending stiffness `ei`, or a `section` {width, thickness} and a `material` {E, yield, density}",
            )),
            (None, Some([w, t]), Some((e, y, rho))) => {
                let section = Section::new(w, t).map_err(|e| prefix("section", e))?;
                let material = Material::new(e, y, rho).map_err(|e| prefix("material", e))?;
                let strip = Strip { section, material };
                Ok((strip.ei(), Some(strip)))
            }
        }
    }
}
