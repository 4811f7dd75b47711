#!/bin/bash
# play, on a few frames: the files exist and hold the frames asked for, the same seed gives the same
# frames (and the same GIF bytes), another seed other frames, two actors render side by side, every
# task renders, and bad input is one line with exit code 2 and no file.
#   bash tests/smoke/play.sh BIN_DIR SCRATCH
set -euo pipefail
bin=$1 out=$2
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
frames_in() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$1"; }
field() { sed -n "s/.*\"$1\":\"\{0,1\}\([^,\"}]*\).*/\1/p" <<< "$2"; }

# A short TD3 run on InvertedPendulum keeps its final actors (actor.bin, actor_target.bin).
"$bin/ch07_td3" --task InvertedPendulum --total-timesteps 300 --random-steps 100 --learning-starts 100 \
  --eval-freq 300 --eval-episodes 1 --out "$out/run" --quiet > /dev/null
for f in actor.bin actor_target.bin; do [ -s "$out/run/$f" ] || fail "the finished run has no $f"; done

play() { "$bin/play" --task InvertedPendulum --actor "$out/run/actor.bin" --actor "$out/run/actor_target.bin" \
  --width 64 --height 48 --episodes 5 --max-frames 5 "$@"; }
a=$(play --seed 3 --gif "$out/a.gif" --mp4 "$out/a.mp4")
b=$(play --seed 3 --gif "$out/b.gif")
c=$(play --seed 4 --gif "$out/c.gif")
[ "$(field frames "$a")" = 5 ] || fail "play reported $(field frames "$a") frames, not 5: $a"
[ "$(field width "$a")" = 128 ] || fail "two panels of 64 pixels should make 128: $a"
for f in a.gif a.mp4; do
  [ "$(frames_in "$out/$f")" = 5 ] || fail "$f holds $(frames_in "$out/$f") frames, not 5"
done
[ "$(field frames_fnv1a64 "$a")" = "$(field frames_fnv1a64 "$b")" ] || fail "the same seed gave other frames"
cmp -s "$out/a.gif" "$out/b.gif" || fail "the same seed gave another GIF"
[ "$(field frames_fnv1a64 "$a")" != "$(field frames_fnv1a64 "$c")" ] || fail "seeds 3 and 4 gave the same frames"
grep -q '"online":{"return"' <<< "$a" && grep -q '"target":{"return"' <<< "$a" || fail "no online and target panels: $a"
ls "$out"/*.partial > /dev/null 2>&1 && fail "a .partial file was left behind"

# Every task renders (a random policy, two frames).
for task in Hopper Walker2d HalfCheetah Ant InvertedPendulum InvertedDoublePendulum; do
  r=$("$bin/play" --task $task --random --width 32 --height 32 --max-frames 2 --gif "$out/$task.gif")
  [ "$(frames_in "$out/$task.gif")" = 2 ] || fail "$task: $(frames_in "$out/$task.gif") frames, not 2"
done

# Bad input: exit code 2, one line naming the problem, nothing written.
refuse() {  # regex, then the arguments
  local want=$1; shift
  set +e
  err=$("$bin/play" "$@" 2>&1 > /dev/null)
  rc=$?
  set -e
  [ $rc = 2 ] || fail "play $* exited $rc, not 2"
  [ "$(wc -l <<< "$err")" = 1 ] || fail "play $* printed more than one line: $err"
  grep -Eq -- "$want" <<< "$err" || fail "play $*: '$err' does not match '$want'"
  [ ! -e "$out/bad.gif" ] || fail "play $* wrote a file"
}
refuse "--actor.*maps 4 numbers to 1; Hopper has 11" --task Hopper --actor "$out/run/actor.bin" --gif "$out/bad.gif"
refuse "not a tensor file" --task InvertedPendulum --actor "$out/run/config.toml" --gif "$out/bad.gif"
refuse "--camera.*allowed: track, fixed" --task InvertedPendulum --random --camera nowhere --gif "$out/bad.gif"
refuse "give --mp4 FILE, --gif FILE or both" --task InvertedPendulum --random
refuse "one or two --actor files, or --random" --task InvertedPendulum --gif "$out/bad.gif"
refuse "must be even" --task InvertedPendulum --random --width 33 --gif "$out/bad.gif"
refuse "unknown task 'Humanoid'" --task Humanoid --random --gif "$out/bad.gif"
refuse "folder does not exist" --task InvertedPendulum --random --gif "$out/no/such/bad.gif"
echo "play: all checks passed"
