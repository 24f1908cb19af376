id: "0902"
name: "Fine Metallic Flake Paint"
category: "paint"
description: "Silver automotive metallic basecoat with fine aluminium flake under a clear coat."
dhr_incidence_deg: 8
dhr:
  - [0.38, 0.4035]
  - [0.39, 0.4212]
  - [0.4, 0.4398]
  - [0.41, 0.4568]
  - [0.42, 0.4707]
  - [0.43, 0.4817]
  - [0.44, 0.4911]
  - [0.45, 0.4976]
  - [0.46, 0.5019]
  - [0.47, 0.5059]
  - [0.48, 0.5094]
  - [0.49, 0.5127]
  - [0.5, 0.5155]
  - [0.51, 0.5179]
  - [0.52, 0.5199]
  - [0.53, 0.5218]
  - [0.54, 0.5233]
  - [0.55, 0.5245]
  - [0.56, 0.5256]
  - [0.57, 0.5265]
  - [0.58, 0.5276]
  - [0.59, 0.5284]
  - [0.6, 0.5292]
  - [0.61, 0.5299]
  - [0.62, 0.5304]
  - [0.63, 0.5308]
  - [0.64, 0.5311]
  - [0.65, 0.5312]
  - [0.66, 0.5311]
  - [0.67, 0.531]
  - [0.68, 0.5305]
  - [0.69, 0.5301]
  - [0.7, 0.5296]
  - [0.71, 0.5291]
  - [0.72, 0.5284]
  - [0.73, 0.5277]
  - [0.74, 0.5271]
  - [0.75, 0.5264]
  - [0.76, 0.5257]
  - [0.77, 0.525]
  - [0.78, 0.5245]
  - [0.79, 0.524]
  - [0.8, 0.5234]
  - [0.81, 0.5227]
  - [0.82, 0.5222]
  - [0.83, 0.5215]
  - [0.84, 0.521]
  - [0.85, 0.5205]
  - [0.86, 0.5198]
  - [0.87, 0.5191]
  - [0.88, 0.5186]
  - [0.89, 0.5179]
  - [0.9, 0.5172]
  - [0.91, 0.5167]
  - [0.92, 0.516]
  - [0.93, 0.5154]
  - [0.94, 0.5148]
  - [0.95, 0.5141]
  - [0.96, 0.5135]
  - [0.97, 0.5129]
  - [0.98, 0.5123]
  - [0.99, 0.5117]
  - [1, 0.511]
reference:
  - wavelength_um: 0.5441
    n: 1.5
    k: 0
    first_surface:
      cauchy: {B: 0.673558, s: 0.378244}
    rho_d: 0.00716416
    rho_v: 9.99949e-31
    tau_deg: 40
    omega_deg: 53.5234
source:
  fitted_by: nefbm fit
  measurements: {file: "0902-fine-metallic-flake-paint.csv", xxh3_128: "dfb1edf1966d15172ec9bd8666532c98", rows: 9, left_out: 0}
  dhr: {file: "0902-fine-metallic-flake-paint-dhr.csv", xxh3_128: "dbc916f164cc73f1c144b6f520ff7242"}
  f0: cauchy
  fixed: {k: 0, n: 1.5}
  ranges: {omega: [20, 80], tau: [3, 40]}
  note: "From the paper (Westlund and Meyer, Tables 1 and 2): the nine out-of-plane rows (geometry, measured BRDF) and its model's values, carried for comparison only. Chosen: the reference wavelength (where the catalog DHR shape equals its green-channel mean, so the green channel shows the fitted reference), the clear-coat index n = 1.5, k = 0 held, tau and Omega kept within the catalog's 3..40 and 20..80 deg, the DHR spectrum's shape (the catalog's hand-shaped one, for the hue) scaled to the DHR the gaussian fit's rows give alone. A cauchy f0: the rows alone would put the DHR 12% higher (tension_log), but they do not determine the lobe's peak, and there the fine paint's near-zero-bistatic curve would lie above the coarse one at every angle, where the paper has them cross at about 18 deg; at this DHR they cross at 20 deg."
  references:
    - wavelength_um: 0.5441
      residuals:
        other: {rows: 9, rms_log: 0.0896679, worst_rel: 0.136108}
        all: {rows: 9, rms_log: 0.0896679, worst_rel: 0.136108}
      dhr: {target: 0.523792, rows_alone: 0.588788, tension_log: 0.116971}
