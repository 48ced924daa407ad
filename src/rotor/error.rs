//! The geared-rotor module's error.

use crate::math::short_number;

/// A failure of the geared-rotor module: an input out of range or a numerical step that
/// failed. Each variant carries the part, the field and the numbers; none a CLI flag.
#[derive(Debug, thiserror::Error)]
pub enum RotorError {
    #[error(transparent)]
    Excitation(#[from] crate::excitation::ExcitationError),
    /// A model parameter out of its range: the part, the field, its value and what it
    /// must be.
    #[error(transparent)]
    Invalid(#[from] crate::math::InvalidValue),
    /// A bore not inside its outer size: `field` must lie in `[0, limit)`, `limit` the
    /// value of `limit_field`.
    #[error(
        "{part}: {field} must be in [0, {limit_field} = {}), got {}",
        short_number(*.limit),
        short_number(*.value)
    )]
    NotInside {
        part: &'static str,
        field: &'static str,
        value: f64,
        limit_field: &'static str,
        limit: f64,
    },
    /// A count below its minimum.
    #[error("{part}: {field} must be at least {min}, got {got}")]
    CountBelow {
        part: &'static str,
        field: &'static str,
        got: usize,
        min: usize,
    },
    /// An odd count where the model needs an even one.
    #[error("{part}: {field} must be even, got {got}")]
    Odd {
        part: &'static str,
        field: &'static str,
        got: usize,
    },
    /// A list with fewer entries than the model needs.
    #[error("{part}: {field} needs at least {min} entries, got {got}")]
    TooFew {
        part: &'static str,
        field: &'static str,
        got: usize,
        min: usize,
    },
    /// A list whose length must match another size.
    #[error("{part}: {field} has {got} entries, must match {other} ({expected})")]
    Length {
        part: &'static str,
        field: &'static str,
        got: usize,
        other: &'static str,
        expected: usize,
    },
    /// A non-finite entry of a vector or matrix (`index` in column-major order).
    #[error("{part}: entry {index} of {field} is not a finite number")]
    NotFinite {
        part: &'static str,
        field: &'static str,
        index: usize,
    },
    /// System matrices that are not square and of one size: the shapes `(rows, columns)`
    /// of M, C (where the step has one) and K.
    #[error(
        "{part}: M {mass:?}{} and K {stiffness:?} must be square and of one size",
        damping.map(|c| format!(", C {c:?}")).unwrap_or_default()
    )]
    Shapes {
        part: &'static str,
        mass: (usize, usize),
        damping: Option<(usize, usize)>,
        stiffness: (usize, usize),
    },
    /// A matrix without inverse (`matrix` names it).
    #[error("{part}: {matrix} is singular")]
    Singular {
        part: &'static str,
        matrix: &'static str,
    },
    /// A mass matrix that is not positive definite (a DOF without inertia).
    #[error(
        "rotor modes: the mass matrix ({dofs} DOFs) is not positive definite (a DOF without inertia?)"
    )]
    MassNotPositiveDefinite { dofs: usize },
    /// The eigendecomposition of the whirl state matrix did not converge.
    #[error(
        "rotor whirl: the eigendecomposition of the {size} x {size} state matrix did not converge"
    )]
    WhirlNotConverged { size: usize },
    /// The two modes of a Rayleigh fit at one frequency.
    #[error(
        "Rayleigh damping: the two mode frequencies must differ, both are {} rad/s",
        short_number(*.omega)
    )]
    EqualFrequencies { omega: f64 },
    /// A model without nodes.
    #[error("rotor model: the model has no nodes")]
    NoNodes,
    /// An item of the model at a node the model does not have.
    #[error("rotor model: {item} {index} refers to node {node}, the model has {nodes} nodes")]
    NodeOutOfRange {
        item: &'static str,
        index: usize,
        node: usize,
        nodes: usize,
    },
    /// A mesh whose pinion and gear are one node.
    #[error("rotor model: mesh {index} joins node {node} to itself")]
    MeshOnOneNode { index: usize, node: usize },
    /// A fixed DOF the model does not have.
    #[error("rotor model: fixed DOF {dof}, the model has {dofs} DOFs")]
    DofOutOfRange { dof: usize, dofs: usize },
    /// An LTCA that does not cover the whole hunting period.
    #[error(
        "mesh excitation: the LTCA holds {samples} samples, the hunting period \
         {meshes} x {positions_per_mesh}"
    )]
    PartialPeriod {
        samples: usize,
        meshes: usize,
        positions_per_mesh: usize,
    },
    /// A pitch-deviation set for another tooth count (`gear` 1 or 2).
    #[error("mesh excitation: gear {gear} has {teeth} teeth, its pitch deviations {deviations}")]
    PitchTeeth {
        gear: usize,
        teeth: u32,
        deviations: usize,
    },
    /// Pitch errors added to an LTCA excitation, which holds its own.
    #[error("mesh excitation: the LTCA excitation already holds its pitch errors")]
    PitchErrorsHeld,
    /// An excitation for another pair than the rotor's.
    #[error("forced response: the excitation is for teeth {excitation:?}, the rotor has {rotor:?}")]
    TeethMismatch {
        excitation: [u32; 2],
        rotor: [u32; 2],
    },
    /// The driving shaft's torsion (global `dof`) is held, so no torque drives it.
    #[error("forced response: the driving shaft's torsion (DOF {dof}, node 0) is held")]
    DriveHeld { dof: usize },
    /// A Newmark step matrix made singular by the mesh stiffness.
    #[error(
        "Newmark steady state: the mesh stiffness {} makes the step matrix singular",
        short_number(*.mesh_stiffness)
    )]
    SingularStep { mesh_stiffness: f64 },
    /// A Newmark response that left the finite numbers.
    #[error("Newmark steady state: the response is not finite in period {period}")]
    Diverged { period: usize },
    /// No periodic steady state within the allowed periods.
    #[error(
        "Newmark steady state: no periodic steady state after {periods} periods (last \
         change {residual:.3e}, tolerance {tolerance:.1e}); more damping or periods"
    )]
    NotConverged {
        periods: usize,
        residual: f64,
        tolerance: f64,
    },
}

#[cfg(test)]
mod tests {
    use crate::rotor::{
        Disk, GearedRotor, PeriodicSystem, Rayleigh, RotorError, ShaftElement, ShaftMaterial,
        SteadySettings,
    };
    use nalgebra::{DMatrix, DVector};

    /// Each refusal prints its part, field, value and limit in plain words.
    #[test]
    fn refusals_name_the_field_the_value_and_the_limit() {
        let e = ShaftElement::new(10.0, 56.0, 60.0, ShaftMaterial::steel()).unwrap_err();
        assert!(matches!(
            e,
            RotorError::NotInside {
                value: 60.0,
                limit: 56.0,
                ..
            }
        ));
        assert_eq!(
            e.to_string(),
            "shaft element: inner_diameter must be in [0, outer_diameter = 56), got 60"
        );
        let e = Disk::annulus(60.0, 56.0, 40.0, 7.85e-9).unwrap_err();
        assert_eq!(
            e.to_string(),
            "rigid disk: bore_radius must be in [0, outer_radius = 56), got 60"
        );
        let e = Rayleigh::fit(-1.0, 0.02, 2.0, 0.02).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Rayleigh damping: omega1 must be positive and finite, got -1"
        );
        let e = Rayleigh::fit(3.0, 0.02, 3.0, 0.05).unwrap_err();
        assert!(
            matches!(e, RotorError::EqualFrequencies { omega: 3.0 }),
            "{e}"
        );
        let mut rotor = GearedRotor::seed_000();
        rotor.elements_per_shaft = 3;
        assert_eq!(
            rotor.model().unwrap_err().to_string(),
            "geared rotor: elements_per_shaft must be even, got 3"
        );
        rotor.elements_per_shaft = 0;
        assert_eq!(
            rotor.model().unwrap_err().to_string(),
            "geared rotor: elements_per_shaft must be at least 2, got 0"
        );
        rotor.elements_per_shaft = 4;
        rotor.teeth[1] = 0;
        assert_eq!(
            rotor.model().unwrap_err().to_string(),
            "geared rotor: teeth[1] must be positive, got 0"
        );
    }

    fn one_dof(steps: usize) -> PeriodicSystem {
        let one = |v: f64| DMatrix::from_element(1, 1, v);
        PeriodicSystem {
            mass: one(1.0),
            damping: one(0.1),
            stiffness: one(100.0),
            mesh_row: DVector::from_element(1, 1.0),
            mesh_stiffness: vec![0.0; steps],
            constant_load: DVector::zeros(1),
            load_shape: DVector::from_element(1, 1.0),
            load: vec![1.0; steps],
            period: 1.0,
        }
    }

    /// The Newmark checks carry the sizes and the entry at fault.
    #[test]
    fn newmark_refusals_carry_the_sizes() {
        let settings = SteadySettings::default();
        let mut s = one_dof(8);
        s.mesh_stiffness.pop();
        assert_eq!(
            s.steady_state(settings).unwrap_err().to_string(),
            "Newmark steady state: mesh_stiffness has 7 entries, must match load (8)"
        );
        let mut s = one_dof(8);
        s.load[3] = f64::NAN;
        assert!(matches!(
            s.steady_state(settings).unwrap_err(),
            RotorError::NotFinite {
                field: "load",
                index: 3,
                ..
            }
        ));
        let mut s = one_dof(8);
        s.damping = DMatrix::zeros(2, 2);
        assert_eq!(
            s.steady_state(settings).unwrap_err().to_string(),
            "Newmark steady state: M (1, 1), C (2, 2) and K (1, 1) must be square and of one size"
        );
        let e = one_dof(1).steady_state(settings).unwrap_err();
        assert_eq!(
            e.to_string(),
            "Newmark steady state: load needs at least 2 entries, got 1"
        );
        let e = one_dof(8)
            .steady_state(SteadySettings {
                max_periods: 0,
                ..settings
            })
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "Newmark steady state: max_periods must be at least 1, got 0"
        );
    }
}
