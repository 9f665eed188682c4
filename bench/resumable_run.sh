# Sourced by the benchmark scripts: one training run that survives being
# stopped. `resumable_run DIR ARGS...` skips a finished run (DIR/result.yaml),
# resumes an unfinished one from its last checkpoint (DIR/state.pt), or
# starts `$tool CONFIG DIR ARGS...` afresh (ARGS: the config file first,
# then hairl_train's flags), logging to DIR.log. It returns 0 when the run
# finished, 1 when it stopped or failed (the log says which).
resumable_run() {
  local dir=$1 config=$2
  shift 2
  if [ -f "$dir/result.yaml" ]; then echo "skip $(basename "$dir") (done)"; return 0; fi
  if [ -f "$dir/state.pt" ]; then
    echo "resume $(basename "$dir")"
    "$tool" --resume "$dir" >> "$dir.log" 2>&1 || { echo "$(basename "$dir") failed: $dir.log"; return 1; }
  else
    echo "start $(basename "$dir")"
    rm -rf "$dir"
    "$tool" "$config" "$dir" "$@" > "$dir.log" 2>&1 || { echo "$(basename "$dir") failed: $dir.log"; return 1; }
  fi
  [ -f "$dir/result.yaml" ]  # stopped: it resumes next time
}

# The value of KEY in a run's result.yaml.
result_value() { sed -n "s/^$2: //p" "$1/result.yaml"; }
