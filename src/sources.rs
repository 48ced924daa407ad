//! # Sources
//!
//! The glossary of what the module docs cite. "Seed 00N" names one of the five source
//! papers the project started from (their texts are kept beside the project, not in
//! the crate); the published works are given in full once here and by author and year
//! in the modules.
//!
//! ## The seed papers
//! | name | subject | used for |
//! |---|---|---|
//! | seed 000 | *Dynamic wear of cylindrical gears*: Archard wear of spur pairs coupled with their dynamics, manufacturing and installation errors | [`crate::cylindrical`] (wear life), [`crate::rotor`] (geared rotor), [`crate::excitation`] (pitch errors, hunting tooth) |
//! | seed 001 | a coupled dynamic wear model of cylindrical gears with cumulative pitch errors, over the hunting-tooth period, with the lubrication regime | [`crate::cylindrical`] (LTCA over the hunting period, lubrication, wear life), [`crate::rotor`] (mesh excitation), [`crate::excitation`] |
//! | seed 002 | the face-gear pair (spur pinion, face gear cut by a shaper) for helicopter reducers: surface wear by Archard's law, TCA, mesh stiffness, the 6-DOF dynamics and vibration signals | [`crate::tca`], [`crate::wear`], [`crate::mesh`], [`crate::stiffness`], [`crate::ltca`], [`crate::excitation`] (USTE), [`crate::dynamics`] |
//! | seed 003 | dynamics of high-contact-ratio spur gears with non-uniform surface wear | [`crate::cylindrical::wear`] (Archard depth along the profiles), the SDOF options of the command line |
//! | seed 004 | high-contact-ratio spur gears: a wear profile in the time-varying mesh stiffness and the nonlinear equations of motion | [`crate::dynamics::sdof`] (the SDOF backlash case) |
//!
//! ## Published works cited
//! Gearing and contact
//! - Litvin, F. L., Fuentes, A. (2004). *Gear Geometry and Applied Theory*, 2nd ed.
//!   Cambridge University Press. (Face-gear generation, limits L1/L2, TCA.)
//! - Archard, J. F. (1953). Contact and rubbing of flat surfaces. *J. Appl. Phys.* 24.
//! - ISO 6336-1:2019 and ISO 6336-3:2006/2019, *Calculation of load capacity of spur
//!   and helical gears*: mesh stiffness $c'$, $c_\gamma$ (part 1, method B) and the
//!   nominal root stress $Y_F$, $Y_S$ (part 3, method B).
//! - Yang, D. C. H., Lin, J. Y. (1987). Hertzian damping, tooth friction and bending
//!   elasticity in gear impact dynamics. *J. Mech. Transm. Autom. Des.* 109.
//! - Tian, X. (2004). *Dynamic simulation for system response of gearbox including
//!   localized gear faults*. MSc thesis, University of Alberta.
//! - Sainsot, P., Velex, P., Duverger, O. (2004). Contribution of gear body to tooth
//!   deflections, a new bidimensional analytical formula. *J. Mech. Des.* 126.
//! - Chaari, F., Fakhfakh, T., Haddar, M. (2009). Analytical modelling of spur gear
//!   tooth crack and influence on gearmesh stiffness. *Eur. J. Mech. A/Solids* 28.
//! - Love, A. E. H. (1929). The stress produced in a semi-infinite solid by pressure on
//!   part of the boundary. *Phil. Trans. R. Soc. A* 228.
//! - Polonsky, I. A., Keer, L. M. (1999). A numerical method for solving rough contact
//!   problems based on the multi-level multi-summation and conjugate gradient
//!   techniques. *Wear* 231.
//! - Vijayakar, S. (1991). A combined surface integral and finite element solution for
//!   a three-dimensional contact problem. *Int. J. Numer. Meth. Eng.* 31.
//! - Kahraman, A., Singh, R. (1991). Interactions between time-varying mesh stiffness
//!   and clearance non-linearities in a geared system. *J. Sound Vib.* 146.
//!
//! Finite elements and sparse linear algebra
//! - Wilson, E. L., Taylor, R. L., Doherty, W. P., Ghaboussi, J. (1973). Incompatible
//!   displacement models. In *Numerical and Computer Methods in Structural Mechanics*,
//!   Academic Press. Simo, J. C., Rifai, M. S. (1990). A class of mixed assumed strain
//!   methods and the method of incompatible modes. *Int. J. Numer. Meth. Eng.* 29.
//! - George, A. (1973). Nested dissection of a regular finite element mesh. *SIAM J.
//!   Numer. Anal.* 10. Lipton, R. J., Rose, D. J., Tarjan, R. E. (1979). Generalized
//!   nested dissection. *SIAM J. Numer. Anal.* 16. Amestoy, P. R., Davis, T. A., Duff,
//!   I. S. (1996). An approximate minimum degree ordering algorithm. *SIAM J. Matrix
//!   Anal. Appl.* 17.
//! - Gilbert, J. R. (1994). Predicting structure in sparse matrix computations. *SIAM J.
//!   Matrix Anal. Appl.* 15. Davis, T. A. (2006). *Direct Methods for Sparse Linear
//!   Systems*. SIAM.
//! - Roache, P. J. (1998). *Verification and Validation in Computational Science and
//!   Engineering*. Hermosa. (Richardson extrapolation with the observed order.)
//!
//! Numerics and signals
//! - Dormand, J. R., Prince, P. J. (1980). A family of embedded Runge-Kutta formulae.
//!   *J. Comput. Appl. Math.* 6. Shampine, L. F. (1986). Some practical Runge-Kutta
//!   formulas. *Math. Comp.* 46 (dense output).
//! - Carlson, B. C. (1995). Numerical computation of real or complex elliptic integrals.
//!   *Numer. Algorithms* 10.
//! - Harris, F. J. (1978). On the use of windows for harmonic analysis with the discrete
//!   Fourier transform. *Proc. IEEE* 66. Heinzel, G., Rüdiger, A., Schilling, R. (2002).
//!   *Spectrum and spectral density estimation by the DFT*. Max Planck Institute report.
//! - Marple, S. L. (1999). Computing the discrete-time analytic signal via FFT. *IEEE
//!   Trans. Signal Process.* 47.
//! - Randall, R. B. (2011). *Vibration-based Condition Monitoring*. Wiley. Samuel, P. D.,
//!   Pines, D. J. (2005). A review of vibration-based techniques for helicopter
//!   transmission diagnostics. *J. Sound Vib.* 282.
