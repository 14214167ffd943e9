#!/usr/bin/env bash
# Rebuilds resources/databases/sample: a folder database for the trident hand with one entry per
# bundled object, each seeded with the hand's template grasp (db add without --grasp). The time in
# the grasps' provenance is fixed (SOURCE_DATE_EPOCH) so the files are the same on every run.
# Usage: scripts/make_sample_database.sh [path/to/graspwright]
set -euo pipefail
cd "$(dirname "$0")/.."
graspwright=${1:-build/app/graspwright}
db=resources/databases/sample
export SOURCE_DATE_EPOCH=1765584000 # 2025-12-13T00:00:00Z
rm -rf "$db"
"$graspwright" db new "$db" --hand resources/hands/trident/trident.gwhand.xml --name trident-sample >/dev/null
add() { "$graspwright" db add "$db" --object "resources/objects/$1" --family "$2" >/dev/null; }
add pen/pen.gwobject.xml pen
add golf_ball/golf_ball.gwobject.xml ball
add tennis_ball/tennis_ball.gwobject.xml ball
add capsule/capsule.gwobject.xml capsule
add barbell/barbell.gwobject.xml barbell
add scissors/scissors.urdf articulated
add hinged_box/hinged_box.urdf articulated
add mug/mug.gwobject.xml mug
add can/can.gwobject.xml can
add box/box.gwobject.xml box
"$graspwright" db check "$db" >/dev/null
echo "make_sample_database: $db rebuilt" >&2
