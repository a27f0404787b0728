#!/usr/bin/env bash
# Rebuild the two default models and the held-out report from ../shared, with the project's
# own pipeline: ingest (MediaPipe + pocketsphinx; cached by clip hash), the committed split,
# build (held-out tuning inside the training split), then the report in docs/ (both sections).
#   bash scripts/build_default_models.sh [SHARED_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
SHARED=${1:-../shared}
export OPENBLAS_NUM_THREADS=1
A=.venv/bin/animeme
C=var/corpora/grid-s1
SPLIT=model_store/models/grid-s1-split.json
ATTR="GRID audio-visual corpus, speaker s1: M. Cooke, J. Barker, S. Cunningham and X. Shao, J. Acoust. Soc. Am. 120(5), 2421-2424 (2006); CC BY 4.0. Model built by animeme from the clips."
LEADS=-0.04,-0.02,0,0.02,0.04
bash scripts/bootstrap.sh
$A ingest-video "$SHARED/corpora/grid-s1" -o "$C" --jobs 2 --split "$SPLIT"
$A build "${C}_train" --kind points -o model_store/models/grid-s1.h5 --name grid-s1 \
    --leads="$LEADS" --heldout "${C}_heldout" --attribution "$ATTR"
# the ARKit model drives other people's avatars: its contexts the corpus never had lean on the
# phonetic prior fully (the free-English protocol's choice, docs/method.md "Free English")
$A build "${C}_train" --kind weights -o model_store/models/grid-s1-arkit.h5 --name grid-s1-arkit \
    --leads="$LEADS" --heldout "${C}_heldout" --attribution "$ATTR" --prior-blend 1
$A report --pair model_store/models/grid-s1.h5="${C}_heldout" \
          --pair model_store/models/grid-s1-arkit.h5="${C}_heldout" -o docs
# Words the model never saw (issue 11): the committed unseen-words split, a model built from its
# training part (never shipped), and the section of docs/evaluation.md it and free text fill.
U=var/corpora/grid-s1-unseen
USPLIT=model_store/models/grid-s1-unseen-split.json
$A split-corpus "$C" --split "$USPLIT" -o "$U"
$A build "${U}_train" --kind points -o var/models/grid-s1-unseen.h5 --name grid-s1-unseen --leads="$LEADS"
$A report-contexts --model var/models/grid-s1-unseen.h5 --heldout "${U}_heldout" --split "$USPLIT" \
    --free-text docs/free-text/harvard-1-5.txt --free-text-model model_store/models/grid-s1.h5 \
    --standard model_store/models/grid-s1.h5="${C}_heldout" -o docs/evaluation.md
$A info model_store/models/grid-s1.h5
$A info model_store/models/grid-s1-arkit.h5
# Free English on other faces (issue 22): CREMA-D actor 1001 captured, a weights model of the
# unseen-words split's training part, and the protocol's section of docs/evaluation.md (the plot
# draws the model before issue 22, taken from git, beside this one).
$A ingest-video "$SHARED/corpora/crema-d-1001" -o var/corpora/crema-d-1001 --split none
$A build "${U}_train" --kind weights -o var/models/grid-s1-unseen-arkit.h5 --name grid-s1-unseen-arkit --leads="$LEADS" \
    --prior-blend 1
git show deb5763:model_store/models/grid-s1-arkit.h5 > var/models/grid-s1-arkit-deb5763.h5
git show b770918:model_store/models/grid-s1-arkit.h5 > var/models/grid-s1-arkit-b770918.h5
$A report-free-english --pair crema-d-1001=model_store/models/grid-s1-arkit.h5=var/corpora/crema-d-1001 \
    --pair "crema-d-1001, before (deb5763)=var/models/grid-s1-arkit-deb5763.h5=var/corpora/crema-d-1001" \
    --pair "crema-d-1001, before (b770918)=var/models/grid-s1-arkit-b770918.h5=var/corpora/crema-d-1001" \
    --pair grid-s1-unseen-words=var/models/grid-s1-unseen-arkit.h5="${U}_heldout" \
    --pair grid-s1-heldout=model_store/models/grid-s1-arkit.h5="${C}_heldout" \
    --pair "grid-s1-heldout, before (deb5763)=var/models/grid-s1-arkit-deb5763.h5=${C}_heldout" \
    --plot crema-d-1001 --before var/models/grid-s1-arkit-deb5763.h5 -o docs/evaluation.md
