id: "0903"
name: "Coarse Metallic Flake Paint"
category: "paint"
description: "Blue metallic paint with coarse aluminium flake in a phthalocyanine-tinted basecoat under a clear coat."
dhr_incidence_deg: 8
dhr:
  - [0.38, 0.6244]
  - [0.39, 0.6785]
  - [0.4, 0.7337]
  - [0.41, 0.7868]
  - [0.42, 0.8326]
  - [0.43, 0.8778]
  - [0.44, 0.919]
  - [0.45, 0.9366]
  - [0.46, 0.9288]
  - [0.47, 0.9101]
  - [0.48, 0.8846]
  - [0.49, 0.8399]
  - [0.5, 0.7701]
  - [0.51, 0.6926]
  - [0.52, 0.6244]
  - [0.53, 0.5672]
  - [0.54, 0.5136]
  - [0.55, 0.4683]
  - [0.56, 0.4293]
  - [0.57, 0.3924]
  - [0.58, 0.359]
  - [0.59, 0.332]
  - [0.6, 0.3122]
  - [0.61, 0.2966]
  - [0.62, 0.2826]
  - [0.63, 0.2711]
  - [0.64, 0.2633]
  - [0.65, 0.2602]
  - [0.66, 0.2617]
  - [0.67, 0.2659]
  - [0.68, 0.2721]
  - [0.69, 0.2794]
  - [0.7, 0.2862]
  - [0.71, 0.293]
  - [0.72, 0.3008]
  - [0.73, 0.3091]
  - [0.74, 0.3179]
  - [0.75, 0.3283]
  - [0.76, 0.3393]
  - [0.77, 0.3512]
  - [0.78, 0.3643]
  - [0.79, 0.3809]
  - [0.8, 0.4022]
  - [0.81, 0.4262]
  - [0.82, 0.4517]
  - [0.83, 0.4772]
  - [0.84, 0.5006]
  - [0.85, 0.5204]
  - [0.86, 0.5375]
  - [0.87, 0.5537]
  - [0.88, 0.5693]
  - [0.89, 0.5838]
  - [0.9, 0.5979]
  - [0.91, 0.6114]
  - [0.92, 0.625]
  - [0.93, 0.638]
  - [0.94, 0.6504]
  - [0.95, 0.6635]
  - [0.96, 0.6759]
  - [0.97, 0.6884]
  - [0.98, 0.7014]
  - [0.99, 0.715]
  - [1, 0.7285]
reference:
  - wavelength_um: 0.5448
    n: 1.5
    k: 0
    first_surface:
      gaussian: {B: 0.66466, s: 0.332905}
    rho_d: 0.0195207
    rho_v: 0.00996784
    tau_deg: 3
    omega_deg: 20
source:
  fitted_by: nefbm fit
  measurements: {file: "0903-coarse-metallic-flake-paint.csv", xxh3_128: "1e2f136a09f3365cd006e628e61bdd8d", rows: 9, left_out: 0}
  dhr: {file: "0903-coarse-metallic-flake-paint-dhr.csv", xxh3_128: "f231119094e4ac2cde2d8fc97460033d"}
  f0: gaussian
  fixed: {k: 0, n: 1.5}
  ranges: {omega: [20, 80], tau: [3, 40]}
  note: "From the paper (Westlund and Meyer, Tables 1 and 2): the nine out-of-plane rows (geometry, measured BRDF) and its model's values, carried for comparison only. Chosen: the reference wavelength (where the catalog DHR shape equals its green-channel mean, so the green channel shows the fitted reference), the clear-coat index n = 1.5, k = 0 held, tau and Omega kept within the catalog's 3..40 and 20..80 deg, the DHR spectrum's shape (the catalog's hand-shaped one, for the hue) scaled to the DHR the gaussian fit's rows give alone. A gaussian f0: a cauchy one fits the rows more closely, but the DHR its rows give (0.87) would, with the paint's blue hue, put the blue DHR above 1."
  references:
    - wavelength_um: 0.5448
      residuals:
        other: {rows: 9, rms_log: 0.0714916, worst_rel: 0.108944}
        all: {rows: 9, rms_log: 0.0714916, worst_rel: 0.108944}
      dhr: {target: 0.491856, rows_alone: 0.491865, tension_log: 1.80685e-05}
