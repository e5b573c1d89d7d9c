#!/usr/bin/env bash
# Trains vrpc's object detector from scratch on the CPU and installs it in
# runtime/perception/models/ (vrpc-yolo.cfg, vrpc-yolo.names, vrpc-yolo.weights):
#   1. `vrpc dataset` renders labelled images of the project's maps (MuJoCo
#      scene, OSMesa, boxes from the segmentation render), 15 % held out;
#   2. Debian's darknet trains the network of vrpc-yolo.cfg (batch 16, no
#      pretrained weights) for ITERATIONS batches (learning rate 0.002, /10 at
#      5/7 and 6/7 of them), then restarts the same schedule from those weights
#      up to RESTART_TO batches (docs/VISION.md);
#   3. bench_detector evaluates the weights on the held-out images (mAP@0.5,
#      latency) through OpenCV dnn, as the runtime loads them.
# Usage: scripts/train-detector.sh   (environment: IMAGES=5000 ITERATIONS=1400
#        RESTART_TO=2500 SEED=1 BUILD=build WORK=$BUILD/detector-train)
#        INIT=W FINETUNE_TO=N scripts/train-detector.sh skips step 2 and goes on
#        from weights W (e.g. the committed ones, which know how many batches they
#        have seen) up to N batches with the restart's schedule, on the data set
#        of step 1: how a change of the data set reaches the committed model
#        without training from scratch again (docs/VISION.md).
# The data set is fixed by SEED; darknet seeds its own augmentation from the
# clock, so two trainings give close, not identical, weights. About 2-4 s per
# iteration on one core (darknet 2018 is single-threaded).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build}"
WORK="${WORK:-$BUILD/detector-train}"
IMAGES="${IMAGES:-5000}"
ITERATIONS="${ITERATIONS:-1400}"
RESTART_TO="${RESTART_TO:-2500}"
SEED="${SEED:-1}"
MODELS="$ROOT/runtime/perception/models"

command -v darknet >/dev/null 2>&1 || bash "$ROOT/scripts/install-deps.sh"
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
ninja -C "$BUILD" vrpc bench_detector

mkdir -p "$WORK"
if [ ! -f "$WORK/data/vrpc.data" ]; then
  "$BUILD/bin/vrpc" dataset -o "$WORK/data" --images "$IMAGES" --seed "$SEED" \
    --map "$ROOT/maps/hospital.yaml" --map "$ROOT/maps/hospital_large.yaml" \
    --map "$ROOT/maps/lab.yaml"
fi

# The training copy of the cfg: batch 16, the schedule scaled to ITERATIONS.
S1=$((ITERATIONS * 5 / 7)); S2=$((ITERATIONS * 6 / 7))
sed -e 's/^batch=1$/batch=16/' -e "s/^max_batches=.*/max_batches=$ITERATIONS/" \
    -e "s/^steps=.*/steps=$S1,$S2/" "$MODELS/vrpc-yolo.cfg" > "$WORK/vrpc-yolo-train.cfg"

# Going on from given weights: the restart's schedule from where they stopped.
if [ -n "${INIT:-}" ]; then
  FROM=$(od -A n -t d4 -j 12 -N 4 "$INIT" | tr -d ' ')   # images seen (darknet header)
  FROM=$((FROM / 16)); TO="${FINETUNE_TO:?FINETUNE_TO=N is needed with INIT}"
  [ "$TO" -gt "$FROM" ] || { echo "train-detector: $INIT has seen $FROM batches already; FINETUNE_TO=$TO" >&2; exit 2; }
  L=$((TO - FROM)); S3=$((FROM + L * 15 / 22)); S4=$((FROM + L * 19 / 22))
  sed -e "s/^max_batches=.*/max_batches=$TO/" -e "s/^steps=.*/steps=$S3,$S4/" \
      "$WORK/vrpc-yolo-train.cfg" > "$WORK/vrpc-yolo-tune.cfg"
  cp "$INIT" "$WORK/init.weights"
  echo "train-detector: from $INIT (batch $FROM) to $TO (log: $WORK/tune.log)"
  (cd "$WORK" && darknet detector train data/vrpc.data vrpc-yolo-tune.cfg init.weights) \
    > "$WORK/tune.log" 2>&1
  cp "$WORK/data/backup/vrpc-yolo-tune_final.weights" "$MODELS/vrpc-yolo.weights"
  "$BUILD/bin/bench_detector" --model "$MODELS" --data "$WORK/data/val.txt" --conf 0.005
  exit 0
fi
echo "train-detector: darknet, $ITERATIONS iterations of 16 images (log: $WORK/train.log)"
(cd "$WORK" && darknet detector train data/vrpc.data vrpc-yolo-train.cfg) > "$WORK/train.log" 2>&1
cp "$WORK/data/backup/vrpc-yolo-train_final.weights" "$WORK/phase1_final.weights"

# The warm restart: the same learning rate again from the phase-1 weights.
L=$((RESTART_TO - ITERATIONS)); S3=$((ITERATIONS + L * 15 / 22)); S4=$((ITERATIONS + L * 19 / 22))
sed -e "s/^max_batches=.*/max_batches=$RESTART_TO/" -e "s/^steps=.*/steps=$S3,$S4/" \
    "$WORK/vrpc-yolo-train.cfg" > "$WORK/vrpc-yolo-train2.cfg"
echo "train-detector: restart to $RESTART_TO iterations (log: $WORK/train2.log)"
(cd "$WORK" && darknet detector train data/vrpc.data vrpc-yolo-train2.cfg phase1_final.weights) \
  > "$WORK/train2.log" 2>&1
cp "$WORK/data/backup/vrpc-yolo-train2_final.weights" "$MODELS/vrpc-yolo.weights"
"$BUILD/bin/bench_detector" --model "$MODELS" --data "$WORK/data/val.txt" --conf 0.005
