# Private parameters of board_detector_node: one per field of
# core::DetectorOptions (include/oneshot_calib/detection/board_detector.h), same names,
# the struct's defaults. Loaded by launch/board_detector.launch.

# Sigma of the 5x5 Gaussian applied before the Sobel filter [px].
gaussian_sigma_px: 0.8
# Edge pixels need at least this gradient magnitude [grey levels / px].
min_gradient: 8.0
# Edge segments shorter than this are dropped [px].
min_segment_length_px: 1.5
# Two collinear segments meeting at a corner may differ in length by this factor [-].
max_segment_length_ratio: 3.0
# Ends of two segments meeting at a corner may be max_end_gap_px [px] plus
# max_end_gap_ratio [-] times the shorter segment's length apart.
max_end_gap_px: 3.0
max_end_gap_ratio: 0.6
# Segments meeting at a corner must be collinear within this angle [deg].
max_collinear_angle_deg: 25.0
# Edge points closer than this to a corner (along the line) are left out of its
# line fits; the X-junction blurs them [px].
corner_exclusion_px: 2.0
# RANSAC line fits: iterations [-] and inlier distance [px].
ransac_iterations: 40
ransac_inlier_px: 0.35
# A line's inliers need a gradient perpendicular to it within this angle [deg].
max_gradient_angle_deg: 20.0
# Fit a quadratic (lens-bent) edge instead of a straight line when each side of the
# corner has at least curvature_min_points edge points [-].
fit_curvature: true
curvature_min_points: 6
# Corner covariance model: each edge offset's least-squares variance times
# edge_noise_correlation [-], plus edge_model_error_px [px] squared.
edge_noise_correlation: 4.0
edge_model_error_px: 0.012
# Corners of squares too small along one axis for their short sides' segments: from
# the long sides' junctions (neighbours across the short side at most
# max_short_side_ratio [-] times the long side, segments plus junction gap, apart),
# located along the long edge by the intensity's point symmetry [-].
short_side_corners: true
max_short_side_ratio: 1.2
# Extend each grid by the rows and columns predicted from its corners, each corner a
# kept candidate near the prediction or refined from the segments meeting there
# (grid_completer.h) [-].
complete_grids: true
# Replace corners that disagree with their row and column neighbours by the grid's
# prediction, and fuse imprecise corners with it (grid_consistency.h) [-].
repair_grid_outliers: true
# Smallest board returned [inner corners].
min_rows: 3
min_cols: 3
# Threads refining the corner candidates; 0: one per core (same output for any number) [-].
detector_threads: 0
# Junction model (junction_model_refiner.h): corners whose local square side is below
# junction_max_square_px [px] (0: off) re-located by a 2-D blurred X-junction fitted to
# the pixels within junction_window_ratio [-] times the side, at most
# junction_max_window_px [px] (8 at most); a fit moving
# the corner more than junction_max_shift_px [px] is not used; junction_model_error_px
# [px] is added to its sigma per axis.
junction_max_square_px: 0.0
junction_window_ratio: 0.7
junction_max_window_px: 8.0
junction_max_shift_px: 0.5
junction_model_error_px: 0.015
# Grid consistency (with repair_grid_outliers): a corner outlier_sigma [-] standard
# deviations (and at least min_outlier_px [px]) from its grid prediction is replaced by
# it, one beyond gross_error_px [px] whatever its variance; at most max_replaced_fraction
# [-] of a board's corners; a corner whose variance exceeds weak_variance_ratio [-] times
# its prediction's is fused with it.
outlier_sigma: 5.0
min_outlier_px: 0.1
gross_error_px: 0.5
max_replaced_fraction: 0.1
weak_variance_ratio: 4.0
