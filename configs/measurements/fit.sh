#!/bin/sh
# Refits the catalog's metallic-flake paints 0902 and 0903 from the files here
# (configs/measurements/README.md says what each holds and what was chosen).
# Run from the repository's root after a build: configs/measurements/fit.sh
set -e
nefbm=${NEFBM:-build/release/bin/nefbm}
m=configs/measurements
fit() {  # id stem name description note
  "$nefbm" fit --measurements $m/$2.csv --dhr $m/$2-dhr.csv --f0 gaussian --fix n=1.5,k=0 \
    --range tau=3..40,omega=20..80 --id "$1" --name "$3" --category paint --description "$4" --note "$5" \
    --out configs/materials/$2.yaml --report $m/reports/$1 --leave-one-out
}
note_common="From the paper (Westlund and Meyer, Tables 1 and 2): the nine out-of-plane rows (geometry, measured BRDF) and its model's values, carried for comparison only. Chosen: the reference wavelength (where the catalog DHR shape equals its green-channel mean, so the green channel shows the fitted reference), a gaussian f0, the clear-coat index n = 1.5, k = 0 held, tau and Omega kept within the catalog's 3..40 and 20..80 deg, the DHR spectrum's shape (the catalog's hand-shaped one, for the hue) scaled to the DHR the rows give alone."
fit "0902" 0902-fine-metallic-flake-paint "Fine Metallic Flake Paint" \
  "Silver automotive metallic basecoat with fine aluminium flake under a clear coat." "$note_common"
fit "0903" 0903-coarse-metallic-flake-paint "Coarse Metallic Flake Paint" \
  "Blue metallic paint with coarse aluminium flake in a phthalocyanine-tinted basecoat under a clear coat." "$note_common"
