//! The process's resident memory, for the per-phase peaks of a solve: Linux's
//! `/proc/self/status` (`VmHWM`, the high-water mark of the resident set) and its reset
//! by writing `5` to `/proc/self/clear_refs` (proc(5)). Where these files are absent
//! (another system) the peaks read 0.

/// High-water mark of the resident memory (MB) since the start or the last
/// [`reset_peak`]; 0 where `/proc/self/status` is absent.
pub fn peak_mb() -> f64 {
    status_kb("VmHWM:").map_or(0.0, |kb| kb / 1024.0)
}

/// Resident memory now (MB); 0 where `/proc/self/status` is absent.
pub fn resident_mb() -> f64 {
    status_kb("VmRSS:").map_or(0.0, |kb| kb / 1024.0)
}

/// Resets the high-water mark to the current resident memory (no effect where the
/// kernel does not allow it; [`peak_mb`] then keeps counting from the start).
pub fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

fn status_kb(key: &str) -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with(key))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Peak resident memory of the phases of a solve (MB); a phase run several times keeps
/// its largest peak. The process peak over all phases is the largest of them.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhasePeaks {
    /// Assembly and factorization of the bodies.
    pub factor_mb: f64,
    /// Condensation onto the flank nodes (the compliance columns).
    pub condensation_mb: f64,
    /// The contact solves (influence matrix, active set).
    pub contact_mb: f64,
}

impl PhasePeaks {
    /// The largest phase peak (MB).
    pub fn max_mb(&self) -> f64 {
        self.factor_mb
            .max(self.condensation_mb)
            .max(self.contact_mb)
    }

    /// Runs `f` as a phase: the high-water mark is reset before and read after, and
    /// `slot` keeps the largest.
    pub fn measure<T>(slot: &mut f64, f: impl FnOnce() -> T) -> T {
        reset_peak();
        let out = f();
        *slot = slot.max(peak_mb());
        out
    }
}

/// Bytes of the stiffness solve per equations^(4/3): the factors of both bodies (the
/// fill of a nested-dissection Cholesky of a 3-D mesh grows as $n^{4/3}$, George 1973)
/// with their assembly, the condensed blocks and the contact. Measured with the
/// five-coordinate dissection ([`super::ordering`], nnz(L) 9.0e8 for both members):
/// `facegear stress --positions 2` on the seed model (5 + 5 teeth, 51x81x4, 972,504
/// equations, both factors held) peaks at 8,711,800 kB (`/usr/bin/time -v`), 92.6 x
/// 972,504^(4/3); 100 leaves 8 % above it. (With the older ordering, nnz(L) 1.1e9,
/// the same model peaked at 10.98 GB, 114 x.)
pub const SOLVE_BYTES_COEFF: f64 = 100.0;

/// Estimated peak memory (bytes) of factoring and condensing models with `equations`
/// equations in all, both factors held, before any assembly.
pub fn solve_bytes_estimate(equations: f64) -> f64 {
    SOLVE_BYTES_COEFF * equations.max(0.0).powf(4.0 / 3.0)
}

/// Bytes per equations^(4/3) when the members are factored and condensed one after the
/// other, each factor released before the next member is assembled
/// (`stiffness::FactorRetention::Release`): the larger member's factor and assembly
/// beside the first member's compliance matrix. Measured on the seed model with the
/// five-coordinate dissection and vertex-cover separators ([`super::ordering`], nnz(L)
/// 9.0e8 for both members): 4,799 MB, and 4,642 MB once the assembly stopped sorting a
/// whole-mesh triplet list (the factor phase of the second member,
/// `factor_peak_memory_mb`; the condensation 4,632 MB, the contact 763 MB), 52.2 and
/// 50.5 x 972,504^(4/3). 55 leaves 9 % above the last, 5 % above the first. (Before the
/// new dissection, nnz(L) 1.1e9, the same model peaked at 5,575..5,639 MB released and
/// 10,753..10,779 MB with both factors held.)
pub const RELEASED_SOLVE_BYTES_COEFF: f64 = 55.0;

/// Estimated peak memory (bytes) of the released solve of models with `equations`
/// equations in all.
pub fn released_solve_bytes_estimate(equations: f64) -> f64 {
    RELEASED_SOLVE_BYTES_COEFF * equations.max(0.0).powf(4.0 / 3.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_estimate_covers_the_measured_seed_run() {
        // Measured peak of the seed `stress --positions 2` run (8,711,800 kB,
        // /usr/bin/time -v), both factors held.
        let measured = 8_711_800.0 * 1024.0;
        let e = solve_bytes_estimate(972_504.0);
        assert!(e >= measured && e <= 1.15 * measured, "{e} vs {measured}");
        // Eight times the equations: 16 times the memory.
        let r = solve_bytes_estimate(8.0 * 972_504.0) / e;
        assert!((r - 16.0).abs() < 1e-9, "{r}");
    }

    #[test]
    fn the_released_estimate_covers_the_measured_seed_run() {
        // Largest phase peak of the released seed `stiffness` run (factor_peak_memory_mb).
        let measured = 4642.0 * 1024.0 * 1024.0;
        let e = released_solve_bytes_estimate(972_504.0);
        assert!(e >= measured && e <= 1.1 * measured, "{e} vs {measured}");
        assert!(e < 0.6 * solve_bytes_estimate(972_504.0));
    }

    #[test]
    fn a_phase_keeps_its_largest_peak() {
        let mut slot = 0.0;
        let v = PhasePeaks::measure(&mut slot, || {
            vec![1u8; 1 << 20].iter().map(|&x| x as u64).sum::<u64>()
        });
        assert_eq!(v, 1 << 20);
        if std::path::Path::new("/proc/self/status").exists() {
            assert!(slot > 0.0 && slot >= resident_mb() * 0.5);
        }
    }
}
