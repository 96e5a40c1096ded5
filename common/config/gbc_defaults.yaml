# gbc configuration: every key at its default (tests/common/config/stage_config_test.cpp checks
# that loading this file gives the default-constructed options, field by field). Every section
# and key is optional: an absent one keeps the default shown here. Lengths are in metres.
# Read with gbc::load_stage_config (common/config/stage_config.h).

segmenter:                              # SegmenterOptions (common/pipeline/segment_mesh.h)
  method: chen                          # chen (Chen & Georganas watershed) | zhang (Zhang et al. region growing) | none (the whole mesh is one part)
  chen:                                 # ChenSegmentationOptions (common/segmentation/chen_segmentation.h), used when method is chen
    neighbourhood: auto                 # when rings is 0: auto (noisy or uniform tessellation: radius_patch; adaptive, edge spread above adaptive_edge_spread: rings_from_density) | rings_from_density (k from #V, narrowed while the boundary is too wide) | radius_patch (geodesic disc of patch_radius_fraction)
    rings: 0                            # fixed k-ring neighbourhood when > 0 (the thesis' form); 0: by neighbourhood, [0, 64]
    adaptive_edge_spread: 6             # auto: 90th / 10th percentile edge length above which the tessellation is adaptive (CAD) and takes the rings, >= 1
    max_rings: 6                        # widest neighbourhood the density rule may reach (thesis: 6 for laser scans), [1, 64]
    max_boundary_fraction: 0.5          # rings: one ring fewer while boundary vertices cover more than this fraction of the area, (0, 1]
    patch_radius_fraction: 0.1          # radius patch: largest disc radius as a fraction of sqrt(area of the vertex's component), (0, 1]
    min_patch_radius_fraction: 0.03     # radius patch: narrowest radius fraction a leaking band may narrow it to, (0, 1]
    patch_narrowing: 0.7                # radius patch: one part per component with the boundary over leaking_boundary_fraction (a leaking band): features again at this x the radius, (0, 1)
    leaking_boundary_fraction: 0.05     # radius patch: boundary area fraction from which one part per component counts as a leak, [0, 1]
    patch_stop_coherence: 0.6           # radius patch: the disc stops growing before |sum A n| / sum A would fall below this (thin parts), [0, 1]
    noise_roughness_ratio: 0.5          # noisy when 5 Taubin steps leave less than this fraction of the one-ring roughness (and it exceeds half the concaveness threshold), (0, 1]
    denoise_iterations: 20              # Taubin iterations on a noisy mesh before its features; 0: never (nor detected), [0, 1000]
    saddle_balance: 0.5                 # noisy mesh: a saddle's weaker fitted principal curvature x radius must exceed this x sqrt(curvature_threshold), [0, 1]
    concaveness_threshold: 0.02         # dimensionless; concave when d_s / scale exceeds it (0.02 ~ a 2-3 degree fold), >= 0
    curvature_threshold: 0.05           # dimensionless; hyperbolic when -K scale^2 exceeds it (integrated angle deficit, rad), >= 0
    use_curvature: true                 # also mark hyperbolic vertices as boundary ("hyperbolic or concave")
    min_part_area_fraction: 0.02        # region merging: regions under this fraction of the area merge into their longest-boundary neighbour, [0, 1)
    threads: 0                          # feature pass threads; 0 = hardware concurrency (results do not depend on it)
  zhang:                                # ZhangSegmentationOptions (common/segmentation/zhang_segmentation.h), used when method is zhang
    curvature_threshold: 0.05           # dimensionless; a vertex is boundary when -K r^2 exceeds it (K of eq. 3.1, r its one-ring radius), >= 0
    boundary_dilation: 1                # rings by which the boundary set grows before region growing (0: Zhang 2002 as published), [0, 16]
    min_part_area_fraction: 0.02        # region merging after growing (0 disables it): regions under this area fraction merge, [0, 1)

fitter:                                 # SuperquadricFitOptions (common/superquadric/fit_superquadric.h)
  min_points: 15                        # fewer points give the status kTooFewPoints (no fit), >= 1
  flatness: 0.001                       # a principal extent below this x the largest is degenerate (collinear / coplanar), [0, 1)
  exploration_points: 200               # points (a fixed-seed subsample) for the starts and the stages; <= 0: all
  refine_points: 1000                   # points of the final refinement (a superset of the exploration ones); <= 0: all
  max_iterations: 30                    # Levenberg-Marquardt iterations per exploration run, >= 1
  refine_iterations: 30                 # Levenberg-Marquardt iterations of the final run, >= 1
  race_iterations: 6                    # > 0: every start runs this many iterations, then only the best go on; 0: no racing
  bend_axes: 1                          # bending is tried on this many axis choices (best tapered/rigid scores first), [1, 3]
  arc_gamma: 0.6                        # rad; a parabola bend estimate beyond this angle adds a start from a fitted circle, >= 0
  switch_candidates: true               # also try the e2-dual of the best rigid start (Liu et al., CVPR 2022)
  symmetry_axis_tolerance: 0.25         # a rigid result keeps z on the symmetry axis if within this fraction of the best residual (one shape, one parametrisation); < 0: off
  fit_tapering: true                    # stage 2: free kx, ky
  fit_bending: true                     # stage 3: free k, alpha (with tapering)
  min_relative_gain: 0.15               # a deformation is kept only if it lowers the trimmed residual by >= this fraction..., [0, 1)
  min_absolute_gain: 0.0002             # ... and by >= this fraction of the bounding-box diagonal (noise-free ties), >= 0
  trim_fraction: 0.75                   # the trimmed residual: mean |r| of this share of the best-fitting points, (0, 1]
  loss: cauchy                          # outlier weighting in every LM run: none | huber | cauchy
  robust_scale_factor: 2.5              # robust scale c = factor x 1.4826 x median |r|, > 0
  noise_floor_factor: 0.45              # skip the deformation stages once the trimmed residual is at most this x the estimated noise sigma; <= 0: never skip
  noise_queries: 100                    # points whose local noise is measured (of the refinement points), >= 0
  noise_neighbours: 16                  # neighbours of each in the local quadric fit (fewer than 8: no noise estimate), >= 0
  seed: 1                               # subsample seed (the fit is deterministic for a given seed), [0, 2^32 - 1]

classifier:                             # the handle classifier (common/classify/handle_classifier.h)
  model: ""                             # handle model file (gbc train), relative to this file; "": the built-in model

planner:                                # HandlePlanOptions (common/pipeline/plan_on_handle.h) and its GraspPlannerOptions (common/grasp/grasp_planner.h)
  fingers: 4                            # n fingertips, [4, 64]; with a hand: the hand's (leave it out)
  wrenches:                             # WrenchOptions (common/grasp/contact_wrenches.h)
    mu: 0.5                             # Coulomb friction coefficient, > 0 (0.5 = glass on metal, thesis 5.2)
    edges: 3                            # edges m of each linearised friction cone, [3, 64] (the thesis uses 3)
    torque_length: auto                 # m; torques divided by it so wrenches and quality are dimensionless; auto: the object's bounding-box diagonal; 0: torques in metres
  method: new                           # force-closure test of the nth finger: new (prop. 21 on the bases of the n-1 fingers, certified) | classic (qhull hull of all wrenches)
  new_test:                             # NewForceClosureOptions (common/grasp/new_force_closure.h), method new
    nth_wrenches: normal                # wrenches of the nth finger tried: normal (the normal force, thesis 5.2) | edges (its cone edges) | normal_and_edges
    best_basis_only: false              # true: only the best basis by measure, Best_Basis (5.2.2 rapidity test); false: every basis (5.2.1)
    tolerance: 1e-06                    # accept when every coefficient of the normalised zero combination exceeds this, >= 0
    basis:                              # WrenchBasisOptions (common/grasp/wrench_basis.h)
      min_hadamard_ratio: 1e-06         # relative rank test: bases whose |det| / prod |b_i|, taken with the force and the torque rows each divided by their largest norm (unit-free), is at or below this are rank-deficient, [0, 1)
      max_bases: 0                      # keep at most this many (highest quality first); 0: all
      measure: normalised_volume        # basis score and quality(L): normalised_volume (|det| of unit wrenches, reproduces table 5.4) | simplex_volume (eq. 4.29 as printed)
  hull:                                 # HullForceClosureOptions (common/grasp/hull_force_closure.h)
    rank_tolerance: 1e-09               # singular values below this times the largest count as zero (rank check before qhull), >= 0
    tolerance: 1e-09                    # force closure iff every facet is farther than this x max |w_i| from the origin, >= 0
  quality_threshold: 0                  # Th: re-draw the n-1 fingers while their basis quality is below (0: no constraint, Th0), >= 0
  quality_quantile: 0.75                # in [0, 1): also re-draw the n-1 fingers below this quantile of their quality over quantile_samples sampled draws (the thesis' per-object threshold; 0.9 ~ Th4); 0: off
  quantile_samples: 200                 # draws of the n-1 fingers sampled for quality_quantile, >= 1
  closed_form_quality: true             # 4 fingers, 3 edges: reject first fingers below quality_threshold, and first fingers closed on their own, in closed form before the elimination (same draws rejected, same grasp; false only to compare)
  force_cone_screen: true               # new test: reject an nth finger whose force the first fingers' cannot balance before the 6-D test, and set their bases up only for one that passes (same distribution of grasps; false only to compare)
  redraw_closed_first: true             # re-draw the n-1 fingers when they are force closure on their own (the thesis draws them 'not in force-closure'; any nth finger would do)
  alpha: 0.9                            # after drawing n-1 fingers: with probability alpha try ONE nth finger, otherwise up to nmax (5.2.2), [0, 1]
  nmax: 0                               # nth fingers tried with the same n-1 fingers in the "many" branch; 0: the number of candidates
  best_of: 1                            # 1: the first force-closure grasp; K > 1: the best of the first K by Ferrari-Canny quality
  min_spacing: 0                        # m; minimum distance between fingertips (with a hand: at least its finger width), >= 0
  alignment_tolerance: 0.05             # n-1 fingers count as aligned when all lie within this fraction of the span from one line (prop. 18), [0, 1)
  max_nth_tests: 1000000                # attempt budget: nth-finger tests in total, >= 1
  max_first_draws: 1000000              # attempt budget: draws of the n-1 fingers, >= 1
  time_budget_ms: 2000                  # ms; wall-clock budget of the search (per hand placement with a hand); <= 0: none
  seed: 1                               # same seed, same candidates, same options: same grasp
  compute_quality: true                 # compute the Ferrari-Canny quality of the result (always done when best_of > 1)
  hand: ""                              # hand model YAML (deploy/hands/dlr4.yaml, human5.yaml), relative to this file; "": free fingertips
  approach_directions: 8                # with a hand: azimuths about the handle's axis tried (each also turned over), >= 1
  min_reachable: 3                      # with a hand: a placement is planned only if every finger reaches at least this many candidates, >= 1
  surface_samples: 1000                 # points spread over the handle's faces join its vertices as candidates, about sqrt(area / this) apart, only on faces larger than that squared (CAD meshes have vertices only where the surface bends), >= 0; 0: vertices only
  check:                                # CertificateCheckOptions (common/grasp/force_closure_certificate.h): the final verify_certificate
    min_hadamard_ratio: 1e-09           # |det B| / prod |b_i| must exceed this (rank 6, not ill-conditioned), >= 0
    negativity: 1e-09                   # every beta_i < -negativity x max |beta_i|, >= 0
    coefficient_tolerance: 1e-06        # |B beta_stored - gamma| <= this x |gamma| (the stored coefficients must prove it), >= 0
