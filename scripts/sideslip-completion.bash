# bash completion for sideslip: its commands, each command's flags and the values of the flags that
# take a fixed set. Load it with `source scripts/sideslip-completion.bash` (or copy it to
# /usr/share/bash-completion/completions/sideslip). Plain bash, no bash-completion package needed.
# tests/cli/completion_test.cpp checks the flags against `sideslip COMMAND --help`.

_sideslip_flags() {
  case $1 in
    run) echo "--vehicle --config --noise --seed --estimators --format --trace --from --to --print-config" ;;
    simulate)
      echo "--maneuver --mu --mu-left --mu-right --speed-kmh --vehicle --maneuver-config --output-step-s" \
        "--integration-step-s --stiffness-friction-exponent --accelerometer-rotation-terms --replay --config" \
        "--from --to --format -o --output"
      ;;
    sweep) echo "--out --jobs --shard --seeds --print-config" ;;
    merge) echo "--out" ;;
    identify)
      echo "--config --vehicle -o --output --format --from --to --linear-ay-fraction --min-speed-mps" \
        "--min-samples --min-r-squared --derivative-half-window-s"
      ;;
    inspect) echo "--config --vehicle -o --output --format" ;;
  esac
  echo "-h --help -V --version"
}

_sideslip() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  local commands="run simulate sweep merge identify inspect help" command="" i
  for ((i = 1; i < COMP_CWORD; i++)); do
    case ${COMP_WORDS[i]} in
      -*) ;;
      *) command=${COMP_WORDS[i]}; break ;;
    esac
  done
  COMPREPLY=()
  if [[ -z $command ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$commands -h --help -V --version" -- "$cur")
    return
  fi
  if [[ $command == help ]]; then
    mapfile -t COMPREPLY < <(compgen -W "${commands% help}" -- "$cur")
    return
  fi
  local values=""
  case $prev in
    --noise) values="paper none" ;;
    --format)
      if [[ $command == identify || $command == inspect || $command == simulate ]]; then
        values="table json"
      else
        values="table json csv"
      fi
      ;;
    --estimators) values="aoki fw ekf fusion" ;;
    --mu) values="high low split" ;;
    --maneuver)
      values="dlc slalom constant_steer constant_steer_mild constant_steer_limit sine_steer sine_steer_mild"
      values+=" sine_steer_limit sine_steer_limit_low_mu straight_bank"
      ;;
    --out) mapfile -t COMPREPLY < <(compgen -d -- "$cur"); return ;;
    --vehicle | --config | --trace | --maneuver-config | --replay | -o | --output)
      mapfile -t COMPREPLY < <(compgen -f -- "$cur")
      return
      ;;
    --seed | --jobs | --seeds | --shard | --mu-left | --mu-right | --speed-kmh | --output-step-s | \
      --integration-step-s | --stiffness-friction-exponent)
      return  # a number: nothing to offer
      ;;
  esac
  if [[ -n $values ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$values" -- "$cur")
  elif [[ $cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W "$(_sideslip_flags "$command")" -- "$cur")
  else
    mapfile -t COMPREPLY < <(compgen -f -- "$cur")  # the maneuver file, the sweep config, shard folders
  fi
}

complete -o filenames -F _sideslip sideslip
