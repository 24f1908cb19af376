#!/bin/sh
# Refits the catalog's metallic-flake paints 0902 and 0903 from the files here
# (configs/measurements/README.md says what each holds and what was chosen).
# Run from the repository's root after a build: configs/measurements/fit.sh
set -e
nefbm=${NEFBM:-build/release/bin/nefbm}
m=configs/measurements
fit() {  # id stem f0 name description note
  "$nefbm" fit --measurements $m/$2.csv --dhr $m/$2-dhr.csv --f0 "$3" --fix n=1.5,k=0 \
    --range tau=3..40,omega=20..80 --id "$1" --name "$4" --category paint --description "$5" --note "$6" \
    --out configs/materials/$2.yaml --report $m/reports/$1 --leave-one-out
}
note_common="From the paper (Westlund and Meyer, Tables 1 and 2): the nine out-of-plane rows (geometry, measured BRDF) and its model's values, carried for comparison only. Chosen: the reference wavelength (where the catalog DHR shape equals its green-channel mean, so the green channel shows the fitted reference), the clear-coat index n = 1.5, k = 0 held, tau and Omega kept within the catalog's 3..40 and 20..80 deg, the DHR spectrum's shape (the catalog's hand-shaped one, for the hue) scaled to the DHR the gaussian fit's rows give alone."
fit "0902" 0902-fine-metallic-flake-paint cauchy "Fine Metallic Flake Paint" \
  "Silver automotive metallic basecoat with fine aluminium flake under a clear coat." \
  "$note_common A cauchy f0: the rows alone would put the DHR 12% higher (tension_log), but they do not determine the lobe's peak, and there the fine paint's near-zero-bistatic curve would lie above the coarse one at every angle, where the paper has them cross at about 18 deg; at this DHR they cross at 20 deg."
fit "0903" 0903-coarse-metallic-flake-paint gaussian "Coarse Metallic Flake Paint" \
  "Blue metallic paint with coarse aluminium flake in a phthalocyanine-tinted basecoat under a clear coat." \
  "$note_common A gaussian f0: a cauchy one fits the rows more closely, but the DHR its rows give (0.87) would, with the paint's blue hue, put the blue DHR above 1."
