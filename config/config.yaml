# Parameters of every figure, from its caption and text (Davis 2019).  Dimensionless unless named.
solver: {rtol: 1.0e-10, atol: 1.0e-12, v_rest: 1.0e-4}
paper_method: {dt: 0.001, T: 20.0}     # fixed-step RK2 (§4): step and final time used by the check
paper_check: {chunks: 2}               # jobs the quoted numbers are dealt over

figures:
  fig03:
    kind: gaptime
    caption: "Figure 3. Gaps against time, simultaneous collision, e_dry = 1, hf23 = h23_0 = 1, h_min = 0.05."
    t_max: 8.0
    scenes: [{St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}]
  fig04:
    kind: gaptime
    caption: "Figure 4. Gaps against time, simultaneous collision, e_dry = 1, hf23 = h23_0 = 2, h_min = 0.05."
    t_max: 10.0
    scenes: [{St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0}, {St: 5.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0},
             {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0}]
  fig05:
    kind: restitution
    caption: "Figure 5. Wet restitution coefficients against St for the conditions of figure 3."
    St: {start: 1.0, stop: 12.0, num: 45}
    xtol: 1.0e-4
    scene: {h_min: 0.05, e_dry: 1.0, hf23: 1.0}
    curves: [{label: "$\\hat h_{23}^f = 1$"}]
  fig06:
    kind: restitution
    caption: "Figure 6. As figure 5 for hf23 = 2; dotted: e12 when the 1-2 pair first separates; shaded: it separates, then re-agglomerates."
    St: {start: 1.0, stop: 12.0, num: 45}
    xtol: 1.0e-4
    show_e12_s: true
    scene: {h_min: 0.05, e_dry: 1.0, hf23: 2.0}
    curves: [{label: "$\\hat h_{23}^f = 2$"}]
  fig07:
    kind: restitution
    caption: "Figure 7. Wet restitution coefficients against St, simultaneous, equal films, e_dry = 1, several h_min."
    St: {start: 1.0, stop: 20.0, num: 39}
    xtol: 1.0e-3
    scene: {e_dry: 1.0, hf23: 1.0}
    curves: [{h_min: 0.005, label: "$\\hat h_{min} = 0.005$"}, {h_min: 0.01, label: "$\\hat h_{min} = 0.01$"},
             {h_min: 0.02, label: "$\\hat h_{min} = 0.02$"}, {h_min: 0.05, label: "$\\hat h_{min} = 0.05$"},
             {h_min: 0.1, label: "$\\hat h_{min} = 0.1$"}]
  fig08:
    kind: map
    caption: "Figure 8. Outcome map, St against h_min, simultaneous collision, hf23 = h23_0 = 2, e_dry = 1."
    St: {start: 2.0, stop: 12.0, num: 21}
    xtol: 1.0e-4
    chunks: 2
    y_levels: 6                 # lines added where a region begins or ends between two lines
    y: {name: h_min, start: 0.01, stop: 0.1, num: 10}
    scene: {e_dry: 1.0, hf23: 2.0}
  fig09:
    kind: gaptime
    caption: "Figure 9. Gaps against time, sequential collision with air gap d23 = 1, e_dry = 1, equal films, h_min = 0.05."
    t_max: 10.0
    scenes: [{St: 4.0, h_min: 0.05, e_dry: 1.0, d23: 1.0}, {St: 8.0, h_min: 0.05, e_dry: 1.0, d23: 1.0}]
  fig10:
    kind: closed_times
    caption: "Figure 10. Contact and separation times (5.6), (5.10) against St/St_s, e_dry = 1 (closed form)."
    St_over_St_s: {start: 0.52, stop: 5.0, num: 300}
    h_min: [0.005, 0.01, 0.02, 0.05, 0.1]
  fig11:
    kind: closed_restitution
    caption: "Figure 11. e12 (5.11, solid) and e23 (5.20c, dashed) against St/St_s, pairwise, equal films (closed form)."
    St_over_St_s: {start: 1.0, stop: 10.0, num: 400}
    h_min: 0.05
    e_dry: [0.5, 0.7, 0.9, 1.0]
  fig12:
    kind: closed_regimes
    caption: "Figure 12. Regime map: d23 against St/St_s; solid (5.12), dashed (5.21); h_min = 0.05, equal films."
    St_over_St_s: {start: 1.0005, stop: 4.0, num: 600}
    h_min: 0.05
    e_dry: [1.0, 0.9, 0.7, 0.5]
    d23_max: 6.0
  fig13:
    kind: gaptime
    caption: "Figure 13. Gaps against time, d23 = 3, e_dry = 0.5, h_min = 0.05, equal films; line h = 1: separation."
    t_max: 20.0
    scenes: [{St: 6.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}, {St: 8.0, h_min: 0.05, e_dry: 0.5, d23: 3.0},
             {St: 10.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}, {St: 12.0, h_min: 0.05, e_dry: 0.5, d23: 3.0},
             {St: 16.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}]
  fig14:
    kind: map
    caption: "Figure 14. Outcome map, St against d23, e_dry = 0.9, h_min = 0.05, equal films."
    St: {start: 3.0, stop: 10.0, num: 15}
    xtol: 1.0e-4
    chunks: 2
    y_levels: 6                 # lines added where a region begins or ends between two lines
    y: {name: d23, start: 0.0, stop: 4.0, num: 11}
    scene: {h_min: 0.05, e_dry: 0.9, hf23: 1.0}
  fig15:
    kind: map
    caption: "Figure 15. Outcome map, St against d23, e_dry = 0.9, h_min = 0.05, hf23 = 2."
    St: {start: 3.0, stop: 10.0, num: 15}
    xtol: 1.0e-4
    chunks: 2
    y_levels: 6                 # lines added where a region begins or ends between two lines
    y: {name: d23, start: 0.0, stop: 4.0, num: 11}
    scene: {h_min: 0.05, e_dry: 0.9, hf23: 2.0}
  fig16:
    kind: glass
    caption: "Figure 16. Two-sphere e against St: glass-transition criterion (solid), h_min fixed at its St_s value (dashed). Experimental points are not in the text."
    St: {start: 0.5, stop: 12.0, num: 300}
    presets: [fig16-stainless, fig16-chrome]
  fig17:
    kind: restitution
    caption: "Figure 17. Three chrome-steel spheres, 12 Pa s oil, doublet model, glass criterion; h23_0 = 10 µm (thick lines) and 20 µm (thin lines). Experimental points are not in the text."
    St: {start: 0.5, stop: 8.0, num: 31}
    xtol: 1.0e-3
    experiments_note: true
    curves: [{preset: fig17-chrome, h23_0_um: 10.0, label: "$h_{23}^0 = 10$ µm"},
             {preset: fig17-chrome, h23_0_um: 20.0, label: "$h_{23}^0 = 20$ µm"}]
  fig18:
    kind: restitution
    caption: "Figure 18. Three chrome-steel spheres, 5.1 Pa s oil, doublet model, glass criterion (p_gt = 21 MPa); h23_0 = 10 µm (thick lines) and 20 µm (thin lines). Experimental points are not in the text."
    St: {start: 0.5, stop: 8.0, num: 31}
    xtol: 1.0e-3
    experiments_note: true
    curves: [{preset: fig18-chrome, h23_0_um: 10.0, label: "$h_{23}^0 = 10$ µm"},
             {preset: fig18-chrome, h23_0_um: 20.0, label: "$h_{23}^0 = 20$ µm"}]

notebooks:                             # literate notebooks, executed and rendered to offline HTML
  cell_timeout: 60                     # seconds per cell
  timeout: 180                         # seconds per notebook
  parts:                               # title (report caption) and how many figures each shows, at least
    01_formulation: {title: "The formulation (§2, §4): force law, dimensionless groups, the invariants and the energy behind the certificates", figures: 2}
    02_simultaneous: {title: "Simultaneous collisions (§5.1, figures 3-8): the outcomes, and why a thicker 2-3 film gives RNC", figures: 5}
    03_pairwise: {title: "Pairwise closed forms (§5.2, figures 9-12): each formula against the solver, the misprints and their derivations", figures: 4}
    04_maps: {title: "Sequential collisions and maps (§5.3-5.4, figures 13-15): the window (5.19), FS/ outcomes, drift-back", figures: 3}
    05_rebound_criteria: {title: "Rebound criteria and the experiments (§6, figures 16-18): h_e, h_g, the glass criterion, the doublet", figures: 3}
    06_speed_accuracy: {title: "Speed against accuracy: the work-precision and stability charts, read for a user choosing a method", figures: 2}
    08_dem: {title: "For discrete-element modellers: where the sequential and soft-sphere models fail, a wet-restitution table, and the paper's law in LAMMPS", figures: 3}
    09_chains: {title: "Chains of N spheres (the project's study): the wet Newton's cradle, a striker of another size, a sphere against a wall", figures: 3}
    10_capillary: {title: "Capillary bridges (§6.1, the paper's first future study): St_s against Ca, figures 8 and 14 at finite Ca, §6.1's water example", figures: 3}
    07_paper_check: {title: "The paper check: every quoted number against the converged one and the paper's RK2, with the evidence", figures: 1}

methods:                               # the speed-against-accuracy and stability studies
  repeats: 3                           # wall time: median of this many runs, in one process
  work_precision:
    caption: "Work-precision: wall time per trajectory against the relative error of e12, e23, five scenes (isolated, fig 3 St 8, fig 13 St 10, St = St_s(1 + 1e-3), h_min = 0.005); red rings: wrong outcome."
  stability:
    caption: "Stability: for the fixed-step RK2 (the paper's) and RK4, the fraction of points of reduced figure 14 and figure 8 grids with each failure of the step, by step size (an outcome is wrong at its T when the converged run read at the same final time T differs); the outcomes wrong only because a run stops at T, and the adaptive methods' record, in the note."

# the step sizes and final times searched for the pair that best explains the paper's numbers;
# T = 150 reads the method's long-time (ultimate) outcome, where the drift-back of figures 14, 15 ends
paper_method_scan: {dt: [0.001, 0.0025, 0.005, 0.01], T: [10.0, 20.0, 40.0, 150.0]}

# Where DEM's pairwise models fail: the sequential-binary and soft-sphere models against the
# exact one on the map scenes (figures/pairwise_models.{csv,pdf}, stokescradle.compare)
pairwise_models:
  maps: [fig08, fig14, fig15]          # the map figures whose scenes are compared
  n_St: 16                             # grid points in St per map
  n_y: 8                               # grid points in the map's other parameter
  stiffness: [1.0e+3, 1.0e+4, 1.0e+5, 1.0e+6, 1.0e+7]   # the soft model's convergence study
  caption: "Pairwise models against the exact one. Top rows: each model's outcome on a 16 x 8 grid of the scenes of figures 8, 14, 15 (cells), the exact bisected boundaries (black), wrong outcomes crossed. Bottom: e12, e23 errors along St (figure 14's scene, d23 = 0); wall time per collision of each model, same run; the soft model's e12 against (5.11) as its contact stiffness grows."

# The project's chain studies (stokescradle.chains; figures/{cradle,striker,wall}.{csv,pdf})
chains:
  cradle:
    N: [2, 7]                          # chains of 2 to 7 equal spheres, films touching
    St: {start: 1.0, stop: 1.0e+4, num: 33, scale: log}
    h_min: 0.05
    e_dry: 0.9
    xtol: 1.0e-4                       # relative, the bisection of each change of partition
    caption: "The wet Newton's cradle: N equal spheres in a line, each solid gap one film thickness, sphere 1 striking. Top: the final partition (agglomerates joined, e.g. 123|4|56|7) against the first pair's St, boundaries bisected to 1e-4; colour the number of agglomerates (N: every sphere apart, FS). Bottom: the last sphere's final speed; arrows at the right edge, the dry cradle of the same chain (St -> inf, hard collisions at h_min with e_dry), which the wet chain approaches as St grows."
  striker:
    St: {start: 2.0, stop: 20.0, num: 19}
    ratio: {start: 0.5, stop: 2.0, num: 13}   # striker radius over target radius (one density)
    h_min: 0.05
    e_dry: 0.9
    xtol: 1.0e-4
    y_levels: 3
    caption: "A striker of radius R1 against two equal target spheres (radius R2, one density, films touching, h_min = 0.05, e_dry = 0.9): the simultaneous-collision outcome over the striker pair's St (its reduced mass and radius) and the radius ratio, boundaries bisected in St to 1e-4 (ticks), labels as in figures 8, 14, 15; at R1/R2 = 1 the line is figure 5's scene at e_dry = 0.9."
  wall:
    St: {start: 1.0, stop: 1000.0, num: 40, scale: log}
    e_dry: [1.0, 0.9, 0.5]
    h_min: 0.05
    caption: "A sphere against a plane wall (the chain's second member of infinite radius and mass): e_wet simulated (circles) on the two-sphere closed form (5.11) with the pair's St built from the sphere's own mass and radius (lines). Bottom: their difference, at round-off."

# Capillary bridges (§6.1; stokescradle.capillary, figures/capillary_{St_s,map,fig14}.{csv,json,pdf}).
# Ca = 3 mu a v_r / (sigma h12_0); the paper's Ca = inf is always added. A map takes its grid,
# bisection and scene from its paper figure (figures: fig08, fig14), Ca one more parameter.
capillary:
  St_s:
    Ca: {start: 0.1, stop: 1.0e+4, num: 21, scale: log}
    quote: [1.0, 4.0, 30.0, 1000.0]    # computed as well, and quoted in the caption
    h_min: 0.05
    e_dry: [0.9, 1.0]
    xtol: 1.0e-8                       # relative, the bisection of St_s on the certified outcome
    caption: "St_s of an isolated equal pair (films touching) with a capillary bridge pulling with 1/Ca while its films overlap, bisected on the certified outcome of the exact model (FA or FS) to 1e-8 (the bisection; the boundary agrees with an independent scipy shooting to 1e-10, tests/test_capillary_figures.py); dashed: the paper's Ca -> inf value (5.11). Bottom: the excess over (5.11), which falls as Ca^(-3/5): the bridge decides near St_s, where the rebound reaches the film edge slowly, even at large Ca."
  map:
    figure: fig08
    Ca: [1.0, 4.0, 30.0]
    caption: "Figure 8's outcome map (St against h_min, simultaneous collision, hf23 = h23_0 = 2, e_dry = 1; its grid and bisected boundaries) at Ca = 1, 4, 30 and the paper's Ca = inf; crosses: grid cells whose outcome the bridge changes."
  fig14:
    figure: fig14
    Ca: [4.0]
    caption: "Figure 14's outcome map (St against d23, e_dry = 0.9, h_min = 0.05, equal films; its grid and bisected boundaries) at Ca = 4 (§6.1's water example); dashed: the boundaries at the paper's Ca = inf; crosses: grid cells whose outcome the bridge changes."

# The paper's law in LAMMPS against the exact model (figures/lammps.{csv,pdf}, stokescradle.lammps.study)
lammps:
  numerics: {steps_per_contact: 20, overlap: 0.1, v_rest: 1.0e-4}    # the three-sphere runs
  pair:
    St: [2.0, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 10.0, 14.0, 20.0, 30.0, 50.0, 100.0]
    h_min: 0.05
    e_dry: 0.9
    numerics: {steps_per_contact: 50, overlap: 0.02}
  maps:                                # coarse grids of the map figures' scenes (y: h_min or d23)
    fig08: {St: [3.0, 5.0, 7.0, 9.0, 11.0], y: [0.02, 0.05, 0.08]}
    fig14: {St: [3.5, 4.0, 5.0, 5.5, 7.0, 9.0], y: [0.0, 1.0, 3.0]}
    fig15: {St: [3.5, 4.0, 5.0, 5.5, 7.0, 9.0], y: [0.0, 1.0, 3.0]}
  line: {figure: fig07, scene: {h_min: 0.05, e_dry: 1.0, hf23: 1.0}, St: [3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0]}
  convergence: {St: 8.0, h_min: 0.05, e_dry: 0.9, steps_per_contact: [10, 20, 50, 100, 200]}
  mpi: {St: 7.0, h_min: 0.05, e_dry: 0.9, d23: 0.0}
  caption: "LAMMPS against the exact model. Top three rows: the three-sphere outcome in LAMMPS (squares filled with its colour) at coarse points of the scenes of figures 8, 14, 15, over the exact map (regions, bisected boundaries in black), wrong outcomes crossed in red; rows: the paper's law as the pair style wet/davis (this project's plugin), LAMMPS's stock wet set-up (granular hooke contact at touching + lubricate's squeeze term capped at h_min, off beyond the film), and the same calibrated per pair so that an isolated pair's e is (5.11) (lubricate's inner gap exp(1 - St_c)). 20 steps per dry contact, overlap at most 10 % of h_min. Bottom: an isolated pair's e against (5.11) (50 steps per contact); e23 of the simultaneous collision of figure 7's scene; the plugin's error in e against steps per dry contact; wall time per collision of each set-up and of the exact model, same run, and the same scene on 2 MPI ranks."

# A wet granular gas in LAMMPS, plugin and stock law (figures/lammps_gas.{csv,pdf}, stokescradle.lammps.gas)
lammps_gas:
  gas: {St: 10.0, h_min: 0.05, e_dry: 0.9, n_side: 6, phi: 0.2, t_end: 10.0, n_out: 10, seed: 20190601,
        steps_per_contact: 20, overlap: 0.05}
  laws: [paper, stock]
  ranks: [1, 2]
  caption: "A freely cooling wet granular gas in LAMMPS: 216 equal spheres in a periodic box at solid fraction 0.2, random velocities with rms relative speed V, St = 10 on V, films 0.1 R (R the sphere radius), h_min = 0.05 of the film, e_dry = 0.9; the paper's law (plugin) against LAMMPS's stock wet set-up (granular + lubricate). Left: kinetic energy with Haff's law (1 + t / tau)^-2 fitted; middle: the number of clusters (spheres joined while their films overlap) over the number of spheres; right: wall time per particle-step, 1 and 2 MPI ranks (newton off), and whether 2 ranks give the 1-rank series to the printed digits."
