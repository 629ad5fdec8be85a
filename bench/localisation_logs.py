"""The logs both localisation experiments run on, and the filter's motion model on their
recorded odometry: shared by bench/localisation_experiment and
bench/global_localisation_experiment, so that both read the same files with the same model."""

# Each log: (corrected log, raw log as recorded), under DATA_DIR.
LOGS = {
    "intel": ("carmen/intel-corrected.log.gz", "radish-raw/intel.clf.bz2"),
    "aces": ("carmen/aces-corrected.log.gz", "radish-raw/aces.clf.bz2"),
    "fr079": ("carmen/freiburg-079-corrected.log.gz", "radish-raw/fr079.clf.bz2"),
    "csail": ("carmen/csail-corrected.log.gz", "radish-raw/mit-csail.clf.bz2"),
}

# The filter's motion model on real odometry (MRPT's Gaussian model: min σ_xy m, σ_xy per metre
# driven, per radian turned; min σ_φ degrees, σ_φ per metre, per radian): localisation_data's
# simulated-odometry model scaled by 1.4, the smallest factor (in tenths) under which, on each
# of the four logs, 95 % of the real odometry steps' errors against the corrected steps lie in
# the model's 95 % region (docs/localisation-experiment.md; bench/localisation_experiment
# --check-odometry prints the measurement).
REAL_MOTION = "0.028,0.14,0.028,1.4,0.07,0.112"


def raw_log_of(corrected):
    """The raw log recorded with a corrected log (both relative to DATA_DIR), None if none."""
    return next((raw for c, raw in LOGS.values() if c == corrected), None)
