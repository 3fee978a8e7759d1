#!/usr/bin/env bash
# ./run.sh              installs what is missing, builds, opens Keypose Studio on the demo session
# ./run.sh analyze ...  the same, then runs the command-line tool: ./run.sh analyze --audio x.wav
# ./run.sh [--lang ja] [SESSION.json] ...   opens the application with those arguments
set -euo pipefail
cd "$(dirname "$0")"
source scripts/dependencies.sh
kp_install_dependencies
kp_build build

# A keypose sub-command (or --version/--help) runs the command-line tool; anything else opens
# the application with those arguments.
case "${1:-}" in
  analyze|evaluate|export|synth|mapping|compare|batch|--version|--help|-h) exec build/bin/keypose "$@" ;;
esac

demo=build/demo/demo-session.json
if [[ ! -f "$demo" && -x build/bin/keypose ]]; then
  # The demo: 40 s at 96 BPM with drums and a drone intro, a dancer in C3D and BVH with a little
  # marker noise, three short gaps, two walking decoys and the true key poses as the reference.
  build/bin/keypose synth --out build/demo --seed 7 --duration 40 --bpm 96 --noise 0.5 --gaps 3 \
    --decoys 2 --demo --quiet || echo "run.sh: could not generate the demo session" >&2
fi
args=("$@")
# Open the demo unless the arguments name a session or files of their own (e.g. --lang ja alone).
opens_files=false
for a in "$@"; do
  case "$a" in *.json|--audio|--motion|-a|-m) opens_files=true ;; esac
done
[[ $opens_files == false && -f "$demo" ]] && args=("$demo" "${args[@]}")

if [[ -z "${DISPLAY:-}" && -z "${WAYLAND_DISPLAY:-}" ]]; then
  cat >&2 <<MSG
No display found, so Keypose Studio cannot open a window here.
Use the command-line tool instead, for example:
  ./run.sh analyze --audio build/demo/music.wav --motion build/demo/motion.c3d
  ./run.sh --help
or run the window under a virtual display:  xvfb-run -a ./run.sh
MSG
  exit 1
fi
exec build/bin/keypose-studio "${args[@]}"
