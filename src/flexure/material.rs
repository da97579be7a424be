//! A flexure's material: Young's modulus E, optionally the yield stress (for the safety
//! factor) and the density; and a few named presets with their sources.

use crate::error::{positive, FlexlabError};

/// A validated linear-elastic isotropic material.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    e: f64,
    yield_stress: Option<f64>,
    density: Option<f64>,
}

impl Material {
    /// Validate and build a material: Young's modulus `e` > 0 (force/length², e.g. Pa),
    /// yield stress > 0 (same units) and density > 0 (mass/length³, e.g. kg/m³) when given.
    /// Errors name `E`, `yield` or `density` (the JS API's keys).
    ///
    /// ```
    /// use flexlab::flexure::material::Material;
    /// let steel = Material::new(193e9, Some(965e6), None).unwrap();
    /// assert_eq!(steel.yield_stress(), Some(965e6));
    /// assert!(Material::new(-1.0, None, None).is_err());
    /// ```
    pub fn new(
        e: f64,
        yield_stress: Option<f64>,
        density: Option<f64>,
    ) -> Result<Self, FlexlabError> {
        Ok(Self {
            e: positive("E", e)?,
            yield_stress: yield_stress.map(|v| positive("yield", v)).transpose()?,
            density: density.map(|v| positive("density", v)).transpose()?,
        })
    }

    /// Young's modulus E (force/length²).
    pub fn e(&self) -> f64 {
        self.e
    }

    /// Yield stress (force/length²), when known.
    pub fn yield_stress(&self) -> Option<f64> {
        self.yield_stress
    }

    /// Density (mass/length³), when known.
    pub fn density(&self) -> Option<f64> {
        self.density
    }
}

/// A named material with its source, in SI units (Pa, kg/m³).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// Short key ("steel301", "pla", ...).
    pub key: &'static str,
    /// Name as shown.
    pub name: &'static str,
    /// Young's modulus (Pa).
    pub e: f64,
    /// Yield stress (Pa); for the polymers the tensile strength of printed parts, a first
    /// estimate (their linear-elastic model is itself a first estimate).
    pub yield_stress: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// A polymer: its linear-elastic model is only a first estimate (creep, rate and
    /// raster dependence).
    pub polymer: bool,
    /// Where the numbers come from.
    pub source: &'static str,
}

impl Preset {
    /// The preset as a [`Material`].
    pub fn material(&self) -> Material {
        Material {
            e: self.e,
            yield_stress: Some(self.yield_stress),
            density: Some(self.density),
        }
    }
}

/// Material presets. Metals: minimum or typical handbook values; polymers (3D printed):
/// typical datasheet values along the raster, for which the linear-elastic model is only a
/// first estimate. Check the supplier's datasheet for a design.
pub const PRESETS: [Preset; 8] = [
    Preset {
        key: "steel301",
        name: "Stainless 301 full hard (paper 002)",
        e: 193e9,
        yield_stress: 965e6,
        density: 7880.0,
        polymer: false,
        source: "E = 193 GPa: paper 002, Section 3; yield ≥ 965 MPa: ASTM A666, grade 301 full hard; density: AISI 301 datasheet",
    },
    Preset {
        key: "spring_steel",
        name: "Spring steel (AISI 1095, hardened)",
        e: 205e9,
        yield_stress: 1500e6,
        density: 7850.0,
        polymer: false,
        source: "typical handbook values for AISI 1095 quenched and tempered (ASM Handbook vol. 1); yield depends strongly on the temper",
    },
    Preset {
        key: "ti64",
        name: "Ti-6Al-4V (annealed)",
        e: 113.8e9,
        yield_stress: 880e6,
        density: 4430.0,
        polymer: false,
        source: "ASM Aerospace Specification Metals, Ti-6Al-4V (Grade 5), annealed",
    },
    Preset {
        key: "al7075",
        name: "Aluminium 7075-T6",
        e: 71.7e9,
        yield_stress: 503e6,
        density: 2810.0,
        polymer: false,
        source: "ASM Aerospace Specification Metals, aluminium 7075-T6",
    },
    Preset {
        key: "pla",
        name: "PLA (3D printed)",
        e: 2.3e9,
        yield_stress: 50e6,
        density: 1240.0,
        polymer: true,
        source: "typical FDM datasheet values (e.g. Ultimaker PLA TDS: tensile modulus ≈ 2.3 GPa, yield ≈ 50 MPa); printed parts vary with raster and infill",
    },
    Preset {
        key: "petg",
        name: "PETG (3D printed)",
        e: 2.0e9,
        yield_stress: 50e6,
        density: 1270.0,
        polymer: true,
        source: "typical FDM datasheet values (e.g. Prusament PETG TDS: E ≈ 1.9 GPa, yield ≈ 47 MPa)",
    },
    Preset {
        key: "nylon",
        name: "Nylon PA12 (3D printed)",
        e: 1.7e9,
        yield_stress: 48e6,
        density: 1010.0,
        polymer: true,
        source: "typical PA12 datasheet values (e.g. EOS PA 2200 / HP PA12: E 1.7–1.8 GPa, tensile strength 48 MPa)",
    },
    Preset {
        key: "pp",
        name: "Polypropylene (3D printed)",
        e: 1.1e9,
        yield_stress: 25e6,
        density: 900.0,
        polymer: true,
        source: "typical PP filament datasheet values (E ≈ 1.1 GPa, yield ≈ 25 MPa)",
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Every preset is a valid material with a unique key.
    #[test]
    fn presets_are_valid_and_unique() {
        for (i, p) in PRESETS.iter().enumerate() {
            let m = Material::new(p.e, Some(p.yield_stress), Some(p.density)).unwrap();
            assert_eq!(m, p.material());
            assert!(PRESETS[..i].iter().all(|q| q.key != p.key), "{}", p.key);
        }
    }
}
