//! `materials()` in the JS API's format: the named material presets of
//! [`crate::flexure::material::PRESETS`] (SI units), for a page's material picker.

use serde::Serialize;

use crate::flexure::material::PRESETS;

/// A named material preset (SI: Pa, kg/m³), the keys of a flexure's `material` input.
#[derive(Debug, Clone, Serialize, PartialEq)]
#[cfg_attr(feature = "ts", derive(ts_rs::TS))]
pub struct MaterialPreset {
    /// Short key ("steel301", "pla", …).
    pub key: &'static str,
    /// Name as shown.
    pub name: &'static str,
    /// Young's modulus (Pa).
    #[serde(rename = "E")]
    pub e: f64,
    /// Yield stress (Pa); for printed polymers the tensile strength, a first estimate.
    #[serde(rename = "yield")]
    pub yield_stress: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// Polymer: the linear-elastic model is only a first estimate for it.
    pub polymer: bool,
    /// Where the numbers come from.
    pub source: &'static str,
}

/// Every preset, in the order of [`PRESETS`].
pub fn materials() -> Vec<MaterialPreset> {
    PRESETS
        .iter()
        .map(|p| MaterialPreset {
            key: p.key,
            name: p.name,
            e: p.e,
            yield_stress: p.yield_stress,
            density: p.density,
            polymer: p.polymer,
            source: p.source,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    /// The paper-002 flexure's material comes first, and the polymers are flagged.
    #[test]
    fn presets_in_js_form() {
        let m = super::materials();
        assert_eq!(m[0].key, "steel301");
        assert_eq!(m[0].e, 193e9);
        assert!(!m[0].polymer);
        assert!(m.iter().any(|p| p.key == "pla" && p.polymer));
    }
}
