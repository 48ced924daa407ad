//! Mesh excitation of the geared rotor over the hunting-tooth period (seeds 000/001;
//! issue 9): the mesh stiffness $k_m(t)$ of each mesh cycle and the static transmission
//! error $e(t)$ from the teeth's pitch deviations.
//!
//! ## Time base
//! $n_s$ samples per mesh cycle $T_m = 1/f_m$, sample $n$ at $t_n = n T_m / n_s$, in mesh
//! cycle $j = \lfloor n / n_s\rfloor$ at phase $\tau = (n \bmod n_s)/n_s$. The period is
//! the hunting-tooth period of [`crate::excitation::hunting`], $N_{ht} =
//! \operatorname{lcm}(z_1, z_2)$ mesh cycles, so $N_{ht} n_s$ samples.
//!
//! ## Mesh stiffness (one of two sources, named by [`StiffnessSource`])
//! - [`StiffnessSource::PotentialEnergy`]: $K(\tau)$ of the cylindrical pair
//!   ([`crate::cylindrical::potential_energy::mesh_stiffness`], new flanks), the sum of
//!   the pairs in contact at their own engagement positions.
//! - [`StiffnessSource::Iso6336RectangularWave`]: ISO 6336-1's single stiffness
//!   $c'b$ times the pairs in contact, a rectangular wave of duty
//!   $\varepsilon_\alpha - 1$ ([`crate::excitation::FourierStiffness::pairs_in_contact`]),
//!   truncated at the harmonic $\lceil n_s/2\rceil - 1$ so that the sampled wave holds
//!   no aliased harmonic (its Gibbs ripple is part of the truncated series).
//!
//! Either repeats every mesh cycle: $k_m(t_n) = K(\tau)$.
//!
//! ## Static transmission error from pitch deviations
//! In mesh cycle $j$ the tooth pair $(i_1, i_2) = (j \bmod z_1,\ j \bmod z_2)$ is in
//! contact (teeth counted from the pair $(0, 0)$ at $j = 0$, as in
//! [`crate::excitation::HuntingTooth`]) and
//! $$e(t) = -E_1(i_1) + E_2(i_2),\qquad E_i(k) = s\,F_{pk,i}\cos\alpha_t\cos\beta_b,$$
//! the cumulative pitch deviations $F_{pk}$ of [`crate::excitation::pitch_error`] put
//! on the line of action (seed 001, $E = f\cos\alpha_t\cos\beta_b$), $s$ a scale (the
//! seed's 20 % / 100 %), constant over the cycle.
//!
//! **Sign.** $e$ enters the mesh force as $F = k_m(\delta - e)$, $\delta$ the
//! compression of [`crate::rotor::mesh`]: $e > 0$ is a gap the mesh must close before
//! it carries load. $F_{pk} > 0$ means that tooth $k$ lies ahead of its nominal place
//! in its own sense of rotation ([`crate::excitation::pitch_error`]): the driving gear's
//! loaded flank then leads into the mate (less gap, hence $-E_1$), the driven gear's
//! loaded flank trails away from it ($+E_2$), the convention of the spur LTCA
//! ([`crate::cylindrical::ltca_hunting`]). Without pitch errors $e = 0$ and the
//! excitation repeats every mesh cycle.
//!
//! ## From the spur LTCA
//! [`MeshExcitation::from_hunting_ltca`] takes $k_m$ and $e = r_{b1}\theta_0$ (the
//! unloaded transmission error: pitch errors and wear) sample by sample over the
//! hunting period, so the double-contact stiffness may change from cycle to cycle.

use crate::cylindrical::CylindricalGearing;
use crate::cylindrical::ltca_hunting::HuntingLtca;
use crate::cylindrical::potential_energy::mesh_stiffness;
use crate::excitation::FourierStiffness;
use crate::excitation::hunting::gcd;
use crate::excitation::pitch_error::{PitchDeviations, mesh_gaps};
use crate::math::InvalidValue;
use crate::rotor::RotorError;
use crate::rotor::geared::GearedRotor;
use std::f64::consts::TAU;

/// Where $k_m(t)$ comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StiffnessSource {
    /// Potential-energy $K(t)$ of a cylindrical pair.
    PotentialEnergy,
    /// ISO 6336-1 $c'b$ times the pairs in contact (rectangular wave).
    Iso6336RectangularWave,
    /// A constant stiffness (no parametric excitation).
    Constant,
    /// $k_m$ and the unloaded transmission error of every sample of the hunting
    /// period from the spur LTCA ([`crate::cylindrical::ltca_hunting`]).
    Ltca,
}

/// $k_m(t)$ and $e(t)$ over the hunting-tooth period.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshExcitation {
    /// Teeth $z_1$ (driving), $z_2$.
    pub teeth: [u32; 2],
    /// Samples per mesh cycle $n_s$.
    pub samples_per_mesh: usize,
    /// $K(\tau)$ at $\tau = i/n_s$, N/mm.
    pub cycle_stiffness: Vec<f64>,
    /// $e$ of each mesh cycle of the hunting period, mm (all zero without errors).
    pub mesh_errors: Vec<f64>,
    /// The source of `cycle_stiffness`.
    pub source: StiffnessSource,
    /// $k_m$ (N/mm) and $e$ (mm) of every sample of the period when they change from
    /// cycle to cycle ([`StiffnessSource::Ltca`]); they then take the place of
    /// `cycle_stiffness` and `mesh_errors` (which hold the period's cycle means).
    pub samples: Option<PeriodSamples>,
}

/// $k_m$ and $e$ sample by sample over the hunting period.
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodSamples {
    pub stiffness: Vec<f64>,
    pub error: Vec<f64>,
}

const PART: &str = "mesh excitation";

fn invalid(field: &'static str, value: f64, expected: &'static str) -> RotorError {
    RotorError::Invalid(InvalidValue {
        part: PART,
        field,
        value,
        expected,
    })
}

fn check_samples_per_mesh(samples_per_mesh: usize) -> Result<(), RotorError> {
    if samples_per_mesh < 4 {
        return Err(RotorError::CountBelow {
            part: PART,
            field: "samples_per_mesh",
            got: samples_per_mesh,
            min: 4,
        });
    }
    Ok(())
}

impl MeshExcitation {
    fn new(
        teeth: [u32; 2],
        cycle_stiffness: Vec<f64>,
        source: StiffnessSource,
    ) -> Result<Self, RotorError> {
        for (field, z) in [("teeth[0]", teeth[0]), ("teeth[1]", teeth[1])] {
            if z == 0 {
                return Err(invalid(field, f64::from(z), "positive"));
            }
        }
        let samples_per_mesh = cycle_stiffness.len();
        check_samples_per_mesh(samples_per_mesh)?;
        if let Some(k) = cycle_stiffness
            .iter()
            .find(|k| !(k.is_finite() && **k > 0.0))
        {
            return Err(invalid("k_m", *k, "positive and finite"));
        }
        let (z1, z2) = (u64::from(teeth[0]), u64::from(teeth[1]));
        let meshes = (z1 * z2 / gcd(z1, z2)) as usize;
        Ok(Self {
            teeth,
            samples_per_mesh,
            cycle_stiffness,
            mesh_errors: vec![0.0; meshes],
            source,
            samples: None,
        })
    }

    /// $k_m$ and the unloaded transmission error $e = r_{b1}\theta_0$ of every sample
    /// of the spur LTCA over the hunting period (pitch errors and wear included):
    /// $n_s$ is the LTCA's positions per mesh cycle, sample $(c, n)$ of the LTCA at
    /// $t = (c + n/n_s) T_m$. Its cycle $c$ holds the teeth $(c \bmod z_1, c \bmod z_2)$
    /// as here.
    ///
    /// # Errors
    /// [`RotorError::PartialPeriod`] when the LTCA does not cover the whole hunting
    /// period, [`RotorError::Invalid`] when a stiffness is not positive.
    pub fn from_hunting_ltca(ltca: &HuntingLtca) -> Result<Self, RotorError> {
        let n_s = ltca.positions_per_mesh;
        let teeth = ltca.teeth.map(|z| z as u32);
        let stiffness: Vec<f64> = ltca.samples.iter().map(|s| s.mesh_stiffness).collect();
        let error: Vec<f64> = ltca.samples.iter().map(|s| s.unloaded_te).collect();
        let mut cycle = vec![0.0; n_s];
        for (i, k) in stiffness.iter().enumerate() {
            cycle[i % n_s] += k;
        }
        let mut exc = Self::new(teeth, cycle, StiffnessSource::Ltca)?;
        let meshes = exc.meshes();
        if stiffness.len() != meshes * n_s {
            return Err(RotorError::PartialPeriod {
                samples: stiffness.len(),
                meshes,
                positions_per_mesh: n_s,
            });
        }
        if let Some(k) = stiffness.iter().find(|k| !(k.is_finite() && **k > 0.0)) {
            return Err(invalid("samples.mesh_stiffness", *k, "positive and finite"));
        }
        exc.cycle_stiffness
            .iter_mut()
            .for_each(|k| *k /= meshes as f64);
        for (c, e) in exc.mesh_errors.iter_mut().enumerate() {
            *e = error[c * n_s..(c + 1) * n_s].iter().sum::<f64>() / n_s as f64;
        }
        exc.samples = Some(PeriodSamples { stiffness, error });
        Ok(exc)
    }

    /// A constant $k_m$ (N/mm) for `teeth`.
    ///
    /// # Errors
    /// [`RotorError::Invalid`] for a zero tooth count or a stiffness that is not
    /// positive, [`RotorError::CountBelow`] for fewer than 4 samples.
    pub fn constant(
        teeth: [u32; 2],
        k_m: f64,
        samples_per_mesh: usize,
    ) -> Result<Self, RotorError> {
        Self::new(
            teeth,
            vec![k_m; samples_per_mesh],
            StiffnessSource::Constant,
        )
    }

    /// ISO 6336-1's rectangular wave for the rotor's pair: $c'b$ from
    /// [`GearedRotor::single_stiffness`], $\varepsilon_\alpha$ from
    /// [`GearedRotor::contact_ratio`].
    ///
    /// # Errors
    /// [`RotorError::Invalid`] when $\varepsilon_\alpha$ is outside $[1, 2]$ (the wave
    /// alternates one and two pairs) or as [`MeshExcitation::constant`].
    pub fn iso6336(rotor: &GearedRotor, samples_per_mesh: usize) -> Result<Self, RotorError> {
        let eps = rotor.contact_ratio();
        if !(1.0..=2.0).contains(&eps) {
            return Err(invalid(
                "contact_ratio",
                eps,
                "in [1, 2] for the rectangular wave",
            ));
        }
        let order = samples_per_mesh.div_ceil(2).saturating_sub(1);
        let wave = FourierStiffness::pairs_in_contact(rotor.single_stiffness(), eps, TAU, order);
        let n = samples_per_mesh.max(1) as f64;
        let k = (0..samples_per_mesh)
            .map(|i| wave.at(i as f64 / n))
            .collect();
        Self::new(rotor.teeth, k, StiffnessSource::Iso6336RectangularWave)
    }

    /// The potential-energy $K(t)$ of `gearing` (new flanks).
    ///
    /// # Errors
    /// As [`MeshExcitation::constant`].
    pub fn potential_energy(
        gearing: &CylindricalGearing,
        samples_per_mesh: usize,
    ) -> Result<Self, RotorError> {
        check_samples_per_mesh(samples_per_mesh)?;
        let k = mesh_stiffness(gearing, [None, None], samples_per_mesh).k;
        let teeth = [gearing.gears[0].teeth, gearing.gears[1].teeth];
        Self::new(teeth, k, StiffnessSource::PotentialEnergy)
    }

    /// Adds the transmission error of the pitch deviations `gear1`, `gear2` (see the
    /// module documentation for the sign) times `scale`, at transverse pressure angle
    /// `alpha_t` and base helix angle `beta_b` (rad).
    ///
    /// # Errors
    /// [`RotorError::PitchTeeth`] when a set's tooth count differs from the pair's,
    /// [`RotorError::Invalid`] when `scale` is not finite, [`RotorError::PitchErrorsHeld`]
    /// for an LTCA excitation (it holds its own).
    pub fn with_pitch_errors(
        mut self,
        gear1: &PitchDeviations,
        gear2: &PitchDeviations,
        alpha_t: f64,
        beta_b: f64,
        scale: f64,
    ) -> Result<Self, RotorError> {
        for (i, set) in [gear1, gear2].iter().enumerate() {
            if set.teeth() != self.teeth[i] as usize {
                return Err(RotorError::PitchTeeth {
                    gear: i + 1,
                    teeth: self.teeth[i],
                    deviations: set.teeth(),
                });
            }
        }
        if !scale.is_finite() {
            return Err(invalid("scale", scale, "finite"));
        }
        if self.samples.is_some() {
            return Err(RotorError::PitchErrorsHeld);
        }
        let [e1, e2] = mesh_gaps(gear1, gear2, alpha_t, beta_b, scale);
        for (j, e) in self.mesh_errors.iter_mut().enumerate() {
            *e = e1[j % e1.len()] + e2[j % e2.len()];
        }
        Ok(self)
    }

    /// Mesh cycles in the hunting-tooth period, $\operatorname{lcm}(z_1, z_2)$.
    pub fn meshes(&self) -> usize {
        self.mesh_errors.len()
    }

    /// Samples in the hunting-tooth period.
    pub fn period_samples(&self) -> usize {
        self.meshes() * self.samples_per_mesh
    }

    /// $k_m$ at sample `n` (taken modulo the period), N/mm.
    pub fn stiffness(&self, n: usize) -> f64 {
        match &self.samples {
            Some(p) => p.stiffness[n % p.stiffness.len()],
            None => self.cycle_stiffness[n % self.samples_per_mesh],
        }
    }

    /// $e$ at sample `n` (taken modulo the period), mm.
    pub fn error(&self, n: usize) -> f64 {
        match &self.samples {
            Some(p) => p.error[n % p.error.len()],
            None => self.mesh_errors[(n / self.samples_per_mesh) % self.meshes()],
        }
    }

    /// Mean of $k_m$ over a mesh cycle, N/mm.
    pub fn mean_stiffness(&self) -> f64 {
        crate::math::SeriesStats::of(&self.cycle_stiffness).mean
    }
}
