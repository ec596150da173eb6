# Every number or outcome the paper quotes that the model determines.  tolerance: half a unit in
# the last quoted digit unless the note says why more.  how: see stokescradle.check.
# expect: the verdict recorded when the converged and paper-method values were last examined; the
# workflow fails if a verdict changes, so a regression (or a silent "fix") cannot pass unnoticed.
- id: fig03.St4.t_contact12
  source: "§5.1, figure 3"
  quoted: 1.01
  tolerance: 0.005
  how: {kind: event, scene: {St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, pair: "12", event: contact}
  expect: reproduced
- id: fig03.St4.t_contact23
  source: "§5.1, figure 3"
  quoted: 2.64
  tolerance: 0.005
  how: {kind: event, scene: {St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, pair: "23", event: contact}
  expect: reproduced
- id: fig03.St8.t_contact12
  source: "§5.1, figure 3"
  quoted: 0.98
  tolerance: 0.005
  how: {kind: event, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, pair: "12", event: contact}
  expect: reproduced
- id: fig03.St8.t_contact23
  source: "§5.1, figure 3 (and §5.2, where it is misprinted 2.71)"
  quoted: 2.17
  tolerance: 0.005
  how: {kind: event, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, pair: "23", event: contact}
  expect: reproduced
- id: fig03.St8.t_separate23
  source: "§5.1, figure 3"
  quoted: 4.41
  tolerance: 0.005
  how: {kind: event, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}, pair: "23", event: separate}
  expect: not_reproduced
  note: "converged 4.3999 (scipy DOP853 at rtol 1e-12 gives 4.39987 independently); the RK2 reading gives 4.43 (dt 0.005), 4.421 (dt 0.001), 4.4008 (dt 5e-4 and below): a fixed-step artefact, but no step of this RK2 reading gives 4.41 together with the other quoted times"
- id: fig03.St4.outcome
  source: "§5.1, figure 3"
  quoted: FA
  how: {kind: outcome, scene: {St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}}
  expect: reproduced
- id: fig03.St8.outcome
  source: "§5.1, figure 3"
  quoted: NC
  how: {kind: outcome, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}}
  expect: reproduced
- id: fig04.St4.outcome
  source: "§5.1, figure 4 ('not shown')"
  quoted: FA
  how: {kind: outcome, scene: {St: 4.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0}}
  expect: reproduced
- id: fig04.St5.outcome
  source: "§5.1, figure 4"
  quoted: RNC
  how: {kind: outcome, scene: {St: 5.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0}}
  expect: reproduced
- id: fig04.St8.outcome
  source: "§5.1, figure 4"
  quoted: FS
  how: {kind: outcome, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, hf23: 2.0}}
  expect: reproduced
- id: fig04.St5_equal_films.outcome
  source: "§5.1 ('St = 5 with h23 = 1 still yields FA (not shown)')"
  quoted: FA
  how: {kind: outcome, scene: {St: 5.0, h_min: 0.05, e_dry: 1.0, hf23: 1.0}}
  expect: not_reproduced
  note: "both methods give NC; the paper's own figure 5 puts NC above St = 4.8, so the sentence contradicts the figure (a misprint, or St = 4 was meant)"
- id: fig05.St_FA_NC
  source: "§5.1, figure 5"
  quoted: 4.8
  tolerance: 0.05
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 1.0, hf23: 1.0}, lo: 4.0, hi: 6.0}
  expect: reproduced
  note: "converged 4.7554; the RK2 reading stopped at T = 20 gives 4.98, run to T = 150 it gives 4.78 (figures/paper_method_scan.csv)"
- id: fig06.St_FA_RNC
  source: "§5.1, figure 6"
  quoted: 4.8
  tolerance: 0.05
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 1.0, hf23: 2.0}, lo: 4.0, hi: 5.5}
  expect: reproduced
- id: fig06.St_RNC_FS
  source: "§5.1, figure 6"
  quoted: 6.0
  tolerance: 0.05
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 1.0, hf23: 2.0}, lo: 5.5, hi: 7.0}
  expect: not_reproduced
  note: "converged boundary 6.0716: above it the 2-3 pair leaves its film by the exact escape test (5.3); the RK2 reading stopped at T = 20 gives 6.74 because a slowly separating pair is still inside its film at T"
- id: fig06.St_temp_sep
  source: "§5.1, figure 6 (lower end of the shaded band)"
  quoted: 4.55
  tolerance: 0.005
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 1.0, hf23: 2.0}, lo: 4.0, hi: 4.75, by: temporary}
  expect: paper_method_only
- id: fig09.St4.t_contact23
  source: "§5.2, figure 9"
  quoted: 4.31
  tolerance: 0.005
  how: {kind: event, scene: {St: 4.0, h_min: 0.05, e_dry: 1.0, d23: 1.0}, pair: "23", event: contact}
  expect: paper_method_only
  note: "letting the 2-3 force act before the films touch would give about 4.58 instead (docs/errata.md#force-from-film-touch)"
- id: fig09.St8.t_contact23
  source: "§5.2, figure 9"
  quoted: 3.42
  tolerance: 0.005
  how: {kind: event, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, d23: 1.0}, pair: "23", event: contact}
  expect: reproduced
- id: fig09.St8.outcome
  source: "§5.2, figure 9"
  quoted: FS
  how: {kind: outcome, scene: {St: 8.0, h_min: 0.05, e_dry: 1.0, d23: 1.0}}
  expect: reproduced
- id: sec52.St_s.e05
  source: "§5.3 (figure 13), Eq. (5.9)"
  quoted: 4.78
  tolerance: 0.005
  how: {kind: closed, expr: St_s, args: {h_min: 0.05, e_dry: 0.5}}
  expect: reproduced
- id: sec52.St_s.e09
  source: "§5.4 (figure 14), Eq. (5.9)"
  quoted: 3.37
  tolerance: 0.005
  how: {kind: closed, expr: St_s, args: {h_min: 0.05, e_dry: 0.9}}
  expect: reproduced
- id: sec52.window_lo
  source: "§5.4, Eq. (5.19)"
  quoted: 5.14
  tolerance: 0.005
  how: {kind: closed, expr: window_lo, args: {h_min: 0.05, e_dry: 0.9}}
  expect: reproduced
- id: sec52.window_hi
  source: "§5.4, Eq. (5.19)"
  quoted: 5.35
  tolerance: 0.005
  how: {kind: closed, expr: window_hi, args: {h_min: 0.05, e_dry: 0.9}}
  expect: reproduced
- id: fig13.branch1
  source: "§5.3, figure 13 (St/St_s of (5.12) at d23 = 3)"
  quoted: 1.50
  tolerance: 0.005
  how: {kind: closed, expr: branch_512_ratio, args: {h_min: 0.05, e_dry: 0.5, d23: 3.0}}
  expect: reproduced
- id: fig13.branch2
  source: "§5.3, figure 13 (St/St_s of (5.21) at d23 = 3)"
  quoted: 2.27
  tolerance: 0.005
  how: {kind: closed, expr: branch_521_ratio, args: {h_min: 0.05, e_dry: 0.5, d23: 3.0}}
  expect: reproduced
- id: fig13.St6.outcome
  source: "§5.3, figure 13"
  quoted: FA
  how: {kind: outcome, scene: {St: 6.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}}
  expect: reproduced
- id: fig13.St8.outcome
  source: "§5.3, figure 13"
  quoted: FS/FA
  how: {kind: outcome, scene: {St: 8.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}}
  expect: reproduced
- id: fig13.St12.outcome
  source: "§5.3, figure 13"
  quoted: FS/NC
  how: {kind: outcome, scene: {St: 12.0, h_min: 0.05, e_dry: 0.5, d23: 3.0}}
  expect: reproduced
- id: fig14.d23_branches_split
  source: "§5.4, figure 14 (d23 of (5.12) at the lower edge of the window (5.19))"
  quoted: 1.88
  tolerance: 0.005
  how: {kind: closed, expr: branch_split, args: {h_min: 0.05, e_dry: 0.9}}
  expect: reproduced
- id: fig14.St_FA_NC
  source: "§5.4, figure 14 (ultimate outcome, at d23 = 3)"
  quoted: 5.35
  tolerance: 0.005
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 0.9, hf23: 1.0, d23: 3.0}, lo: 4.5, hi: 6.5, by: ultimate}
  expect: not_reproduced
  note: "simulated FA/NC boundary 5.1897 at d23 = 1 to 4 (5.153 at d23 = 0); 5.35 is the upper edge of the window (5.19). With equal films sphere 1 does catch the 2-3 pair for 5.19 < St < 5.35, but the final state is NC, not FA (with hf23 = 2 the FA boundary does sit at the window edge: fig15.St_FA_RNC). Just above the boundary the 2-3 pair drifts back after a time that grows without bound, so runs there need t_max up to 1e6. The paper's RK2 run long (dt = 0.01, T = 150: figures/paper_method_scan.csv) gives 5.3555 at d23 = 0, and at d23 = 3 an outcome that alternates between FA and NC over 5.28 < St < 5.38 (to 5.42 at T = 400), as the drift-back is caught on one step or the next: bisected 5.3804, edges at 5.3125, 5.3475, 5.3725. The quoted 5.35 lies inside that band: run long, the paper's method does not place this boundary to better than 0.1"
- id: fig15.St_FA_RNC
  source: "§5.4, figure 15 (ultimate outcome, at d23 = 3)"
  quoted: 5.35
  tolerance: 0.005
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 0.9, hf23: 2.0, d23: 3.0}, lo: 4.5, hi: 6.0, by: ultimate}
  expect: reproduced
  note: "5.3462 for d23 = 0 to 3, equal to the window edge (5.19) to 1e-6; with t_max = 1e4 instead of 1e6 the drift-back runs near the boundary end undetermined and the bisected value falls to 5.3443"
- id: fig15.St_RNC_FS
  source: "§5.4, figure 15 (ultimate outcome, at d23 = 3)"
  quoted: 6.55
  tolerance: 0.005
  how: {kind: transition, scene: {h_min: 0.05, e_dry: 0.9, hf23: 2.0, d23: 3.0}, lo: 6.0, hi: 7.5, by: ultimate}
  expect: not_reproduced
  note: "converged 6.5691 for every d23 in 0-4 (rounds to 6.57); the RK2 reading stopped at T = 20 finds no FS in the bracket"
- id: fig15.d23_FS_first
  source: "§5.4, figure 15 (smallest d23 with a full separation before the final state, at St = 5.36)"
  quoted: 1.8
  tolerance: 0.05
  how: {kind: transition, variable: d23, scene: {St: 5.36, h_min: 0.05, e_dry: 0.9, hf23: 2.0}, lo: 1.0, hi: 3.0, by: prefix}
  expect: reproduced
- id: fig16.chrome.St_s
  source: "§6.4, figure 16 (glass transition, p_gt = 21 MPa)"
  quoted: 1.7
  tolerance: 0.05
  how: {kind: closed, expr: glass_St_s, args: {preset: fig16-chrome}}
  expect: reproduced
- id: fig16.stainless.St_s
  source: "§6.4, figure 16 (glass transition, p_gt = 26 MPa)"
  quoted: 1.5
  tolerance: 0.05
  how: {kind: closed, expr: glass_St_s, args: {preset: fig16-stainless}}
  expect: reproduced
- id: fig17.St_FA_RNC
  source: "§6.4, figure 17 (h23_0 = 10 um)"
  quoted: 1.6
  tolerance: 0.05
  how: {kind: transition, scene: {preset: fig17-chrome, h23_0_um: 10.0}, lo: 1.0, hi: 2.5}
  expect: not_reproduced
  note: "converged 1.784, RK2 1.839; the boundary does not depend on h23_0 (1-20 µm) and is 1.662 with p_gt = 21 MPa: the quoted 1.6 needs a parameter the text does not give"
- id: fig17.St_RNC_FS
  source: "§6.4, figure 17 (h23_0 = 10 um)"
  quoted: 3.8
  tolerance: 0.05
  how: {kind: transition, scene: {preset: fig17-chrome, h23_0_um: 10.0}, lo: 3.0, hi: 5.0}
  expect: not_reproduced
  note: "converged 3.704, RK2 4.379; strongly dependent on h23_0: 5.99 (1 µm), 3.70 (10 µm), 3.03 (20 µm); 3.69 with p_gt = 21 MPa"
- id: sec63.h_e
  source: "§6.3, Eq. (6.3), Donahue et al. (2010b) parameters (um)"
  quoted: 5.0
  tolerance: 0.5
  how: {kind: closed, expr: h_e, args: {preset: sec63-donahue, v_r: 0.5}}
  expect: reproduced
- id: sec63.h_g
  source: "§6.3, Eq. (6.4), Donahue et al. (2010b) parameters (um)"
  quoted: 18.0
  tolerance: 0.5
  how: {kind: closed, expr: h_g, args: {preset: sec63-donahue, v_r: 0.5}}
  expect: not_reproduced
  note: "(6.4) with the stated numbers gives 15.1 µm; 18 µm needs v_r = 0.71 m/s, or a = 9.0 mm, or p_gt = 353 MPa (docs/errata.md#s63-h-g)"