//! The two-shaft geared rotor of seed 000: a driving shaft (60 mm) and a driven shaft
//! (100 mm), each 300 mm long on two bearings at its ends (seed table 2, no bearing
//! damping), a spur pair 28/56, m_n 4 mm, 20 deg, b 40 mm at mid-span, bore radii
//! 30/50 mm, steel.
//!
//! Nodes $0..n_e$ are the driving shaft, $n_e + 1 .. 2n_e + 1$ the driven shaft, both
//! from $z = 0$ to $z = L$, the gears on the middle nodes. The driven shaft spins at
//! $-z_1/z_2$ times the driving speed. The gears are annulus disks
//! ([`crate::rotor::disk`]) out to the reference radius. The default mesh stiffness is
//! ISO 6336-1's mean value $c_{\gamma\alpha} b = c'(0.75\varepsilon_\alpha + 0.25)\,b$
//! ([`crate::excitation::iso6336_single_stiffness`]), with the transverse contact ratio
//! $\varepsilon_\alpha = [\sqrt{r_{a1}^2 - r_{b1}^2} + \sqrt{r_{a2}^2 - r_{b2}^2} -
//! a\sin\alpha_t]/(\pi m_n \cos\alpha_t)$ of the standard (x = 0) pair.

use crate::excitation::iso6336_single_stiffness;
use crate::rotor::RotorError;
use crate::rotor::beam::{ShaftElement, ShaftMaterial};
use crate::rotor::bearing::Bearing;
use crate::rotor::disk::{Disk, STEEL_DENSITY};
use crate::rotor::mesh::MeshGeometry;
use crate::rotor::model::{PlacedDisk, PlacedElement, PlacedMesh, RotorModel};
use std::f64::consts::PI;

/// Parameters of a two-shaft spur or helical geared rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct GearedRotor {
    /// Teeth $z_1$, $z_2$.
    pub teeth: [u32; 2],
    /// Normal module, mm.
    pub normal_module: f64,
    /// Normal pressure angle, rad.
    pub pressure_angle: f64,
    /// Helix angle, rad (+: right-hand pinion).
    pub helix_angle: f64,
    /// Face width, mm.
    pub face_width: f64,
    /// Bore radii of the gears, mm.
    pub bore_radii: [f64; 2],
    /// Shaft diameters, mm.
    pub shaft_diameters: [f64; 2],
    /// Shaft length, mm.
    pub shaft_length: f64,
    /// Elements per shaft (even, so that the gear sits on a node at mid-span).
    pub elements_per_shaft: usize,
    /// Bearing at each shaft end.
    pub bearing: Bearing,
    /// Shaft material.
    pub material: ShaftMaterial,
    /// Mesh stiffness, N/mm; `None`: the ISO 6336 mean value.
    pub mesh_stiffness: Option<f64>,
}

impl GearedRotor {
    /// Seed 000's rotor.
    pub fn seed_000() -> Self {
        Self {
            teeth: [28, 56],
            normal_module: 4.0,
            pressure_angle: 20f64.to_radians(),
            helix_angle: 0.0,
            face_width: 40.0,
            bore_radii: [30.0, 50.0],
            shaft_diameters: [60.0, 100.0],
            shaft_length: 300.0,
            elements_per_shaft: 10,
            bearing: Bearing::seed_000(),
            material: ShaftMaterial::steel(),
            mesh_stiffness: None,
        }
    }

    /// Transverse pressure angle and base helix angle.
    fn angles(&self) -> (f64, f64) {
        crate::excitation::pitch_error::transverse_angles(self.pressure_angle, self.helix_angle)
    }

    /// Reference radii $m_n z / (2\cos\beta)$, mm.
    pub fn pitch_radii(&self) -> [f64; 2] {
        self.teeth
            .map(|z| self.normal_module * f64::from(z) / (2.0 * self.helix_angle.cos()))
    }

    /// Transverse contact ratio of the standard pair (addendum $m_n$).
    ///
    /// # Example
    /// ```
    /// use facegear::rotor::GearedRotor;
    ///
    /// // Seed 000's 28/56 pair, m 4 mm, 20 deg, by hand: (sqrt(60^2 - 52.623^2) +
    /// // sqrt(116^2 - 105.246^2) - 168 sin 20) / (4 pi cos 20) = 1.7058.
    /// let eps = GearedRotor::seed_000().contact_ratio();
    /// assert!((eps - 1.7058).abs() < 1e-4);
    /// ```
    pub fn contact_ratio(&self) -> f64 {
        let (at, _) = self.angles();
        let r = self.pitch_radii();
        let mt = self.normal_module / self.helix_angle.cos();
        let path: f64 = r
            .iter()
            .map(|r| ((r + self.normal_module).powi(2) - (r * at.cos()).powi(2)).sqrt())
            .sum();
        (path - (r[0] + r[1]) * at.sin()) / (PI * mt * at.cos())
    }

    /// ISO 6336-1's single stiffness of one tooth pair over the face width, $c'b$, N/mm.
    pub fn single_stiffness(&self) -> f64 {
        let cb = self.helix_angle.cos().powi(3);
        let c_single = iso6336_single_stiffness(
            f64::from(self.teeth[0]) / cb,
            f64::from(self.teeth[1]) / cb,
            0.0,
            0.0,
            1.25,
            self.pressure_angle.to_degrees(),
            self.helix_angle,
        );
        // N/(mm um) per mm of face width -> N/mm.
        c_single * self.face_width * 1e3
    }

    /// The mesh stiffness used, N/mm.
    pub fn mesh_stiffness(&self) -> f64 {
        self.mesh_stiffness
            .unwrap_or_else(|| self.single_stiffness() * (0.75 * self.contact_ratio() + 0.25))
    }

    /// Node of the driving gear and of the driven gear.
    pub fn gear_nodes(&self) -> [usize; 2] {
        let ne = self.elements_per_shaft;
        [ne / 2, ne + 1 + ne / 2]
    }

    /// The assembled model.
    ///
    /// # Errors
    /// [`RotorError::CountBelow`] or [`RotorError::Odd`] for `elements_per_shaft`,
    /// [`RotorError::Invalid`] naming any other invalid parameter, or the errors of
    /// [`RotorModel::validate`].
    pub fn model(&self) -> Result<RotorModel, RotorError> {
        let ne = self.elements_per_shaft;
        let part = "geared rotor";
        let field = "elements_per_shaft";
        if ne < 2 {
            return Err(RotorError::CountBelow {
                part,
                field,
                got: ne,
                min: 2,
            });
        }
        if !ne.is_multiple_of(2) {
            return Err(RotorError::Odd {
                part,
                field,
                got: ne,
            });
        }
        for (field, z) in [("teeth[0]", self.teeth[0]), ("teeth[1]", self.teeth[1])] {
            if z == 0 {
                return Err(RotorError::Invalid(crate::math::InvalidValue {
                    part,
                    field,
                    value: f64::from(z),
                    expected: "positive",
                }));
            }
        }
        let ratio = [1.0, -f64::from(self.teeth[0]) / f64::from(self.teeth[1])];
        let r = self.pitch_radii();
        let mut model = RotorModel {
            nodes: 2 * (ne + 1),
            ..Default::default()
        };
        for s in 0..2 {
            let first = s * (ne + 1);
            let el = ShaftElement::new(
                self.shaft_length / ne as f64,
                self.shaft_diameters[s],
                0.0,
                self.material,
            )?;
            for e in 0..ne {
                model.elements.push(PlacedElement {
                    left: first + e,
                    element: el,
                    speed_ratio: ratio[s],
                });
            }
            model.bearings.push((first, self.bearing));
            model.bearings.push((first + ne, self.bearing));
            model.disks.push(PlacedDisk {
                node: first + ne / 2,
                disk: Disk::annulus(self.bore_radii[s], r[s], self.face_width, STEEL_DENSITY)?,
                speed_ratio: ratio[s],
            });
        }
        let (at, bb) = self.angles();
        let [p, g] = self.gear_nodes();
        model.meshes.push(PlacedMesh {
            pinion: p,
            gear: g,
            geometry: MeshGeometry {
                pinion_pitch_radius: r[0],
                gear_pitch_radius: r[1],
                pressure_angle: at,
                base_helix_angle: bb,
            },
            stiffness: self.mesh_stiffness(),
        });
        model.validate()?;
        Ok(model)
    }
}
