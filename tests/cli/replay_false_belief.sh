#!/usr/bin/env bash
# selfsim replay answers the shipped false-belief scripts as the psychology says (the expected
# answers are the ones written in the scripts' comments, not copied from the program).
set -euo pipefail
selfsim=$1
root=$2
dir=$root/examples/false_belief
status=0

expect() {  # expect NAME SCENE SCRIPT EXPECTED
  local actual
  actual=$("$selfsim" replay "$dir/$2" "$dir/$3")
  if [[ "$actual" != "$4" ]]; then
    echo "FAIL: $1"
    diff <(echo "$4") <(echo "$actual") || true
    status=1
  fi
}

expect "Sally-Anne, first order" scene.json sally_anne.events "where is marble: box
where does sally think marble is: basket
where does anne think marble is: box
where does anne think sally thinks marble is: basket
where does sally think anne thinks marble is: basket
sally believes marble in basket: yes
sally knows marble in basket: no
anne knows marble in box: yes
anne knows sally believes marble in basket: yes"

expect "true-belief control" scene.json sally_anne_control.events "where is marble: box
where does sally think marble is: box
where does anne think sally thinks marble is: box
sally believes marble in box: yes
sally knows marble in box: yes
sally believes marble in basket: no"

expect "second order" scene.json second_order.events "where is marble: box
where does sally think marble is: box
where does anne think marble is: box
where does anne think sally thinks marble is: basket
anne believes sally believes marble in basket: yes
anne knows sally believes marble in basket: no
where does anne think sally is: outside"

expect "third order, minds three deep" scene_depth3.json third_order.events "where is marble: box
where does sally think marble is: box
where does tom think marble is: box
where does tom think sally thinks marble is: basket
where does anne think sally thinks marble is: box
where does anne think tom thinks marble is: box
where does anne think tom thinks sally thinks marble is: basket
where does mia think marble is: unknown"

exit $status
