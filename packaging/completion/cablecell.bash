# bash completion for cablecell(1)                           -*- shell-script -*-
# SPDX-License-Identifier: GPL-3.0-or-later
# Written by `cablecell-docgen bash` from the program's option tables; do not edit.
_cablecell() {
  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD - 1]}
  COMPREPLY=()
  if ((COMP_CWORD == 1)); then
    COMPREPLY=($(compgen -W 'validate example info tensions feasibility bounds offline map report export open --help --version' -- "$cur"))
    return
  fi
  local command=${COMP_WORDS[1]}
  # The value of the option before the cursor.
  case "$command $prev" in
    'validate --json') ;;
    'example -o') COMPREPLY=($(compgen -f -- "$cur")); return ;;
    'example --output') COMPREPLY=($(compgen -f -- "$cur")); return ;;
    'example --json') ;;
    'info --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'info --json') ;;
    'tensions --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'tensions --r') return ;;
    'tensions --pose') return ;;
    'tensions --acc') return ;;
    'tensions --alpha') return ;;
    'tensions --omega') return ;;
    'tensions --wrench') return ;;
    'tensions --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'tensions --json') ;;
    'feasibility --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'feasibility --r') return ;;
    'feasibility --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'feasibility --no-interference') ;;
    'feasibility --max-failures') return ;;
    'feasibility --json') ;;
    'bounds --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'bounds --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'bounds --general') ;;
    'bounds --progress') ;;
    'bounds --json') ;;
    'offline --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'offline --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'offline --general') ;;
    'offline --progress') ;;
    'offline --json') ;;
    'offline --trajectory') return ;;
    'offline --criterion') COMPREPLY=($(compgen -W 'tensions compliance energy' -- "$cur")); return ;;
    'offline --energy') COMPREPLY=($(compgen -W 'absolute motoring regenerative' -- "$cur")); return ;;
    'map --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'map --params') return ;;
    'map --grid') return ;;
    'map --fix') return ;;
    'map --range') return ;;
    'map --profile') ;;
    'map --from') return ;;
    'map --direction') COMPREPLY=($(compgen -W 'ID=V,... group:ID' -- "$cur")); return ;;
    'map --samples') return ;;
    'map --span') return ;;
    'map --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'map --no-interference') ;;
    'map --no-bounds') ;;
    'map --general') ;;
    'map --out') COMPREPLY=($(compgen -d -- "$cur")); return ;;
    'map --progress') ;;
    'map --json') ;;
    'report --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'report --trajectory') return ;;
    'report --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'report --energy') COMPREPLY=($(compgen -W 'absolute motoring regenerative' -- "$cur")); return ;;
    'report --iterations') return ;;
    'report --step') return ;;
    'report --out') COMPREPLY=($(compgen -d -- "$cur")); return ;;
    'report --progress') ;;
    'report --json') ;;
    'export --example') COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")); return ;;
    'export --out') COMPREPLY=($(compgen -d -- "$cur")); return ;;
    'export --mode') COMPREPLY=($(compgen -W 'online offline rmin' -- "$cur")); return ;;
    'export --trajectory') return ;;
    'export --model') COMPREPLY=($(compgen -W 'straight hefty catenary' -- "$cur")); return ;;
    'export --energy') COMPREPLY=($(compgen -W 'absolute motoring regenerative' -- "$cur")); return ;;
    'export --iterations') return ;;
    'export --step') return ;;
    'export --ros2') ;;
    'export --progress') ;;
    'export --json') ;;
  esac
  local options
  case $command in
    validate) options='--json --help' ;;
    example) options='-o --output --json --help' ;;
    info) options='--example --json --help' ;;
    tensions) options='--example --r --pose --acc --alpha --omega --wrench --model --json --help' ;;
    feasibility) options='--example --r --model --no-interference --max-failures --json --help' ;;
    bounds) options='--example --model --general --progress --json --help' ;;
    offline) options='--example --model --general --progress --json --trajectory --criterion --energy --help' ;;
    map) options='--example --params --grid --fix --range --profile --from --direction --samples --span --model --no-interference --no-bounds --general --out --progress --json --help' ;;
    report) options='--example --trajectory --model --energy --iterations --step --out --progress --json --help' ;;
    export) options='--example --out --mode --trajectory --model --energy --iterations --step --ros2 --progress --json --help' ;;
    open) COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur")); return ;;
    *) return ;;
  esac
  if [[ $cur == -* ]]; then
    COMPREPLY=($(compgen -W "$options" -- "$cur"))
    return
  fi
  case $command in
    example) COMPREPLY=($(compgen -W 'paper-2014 paper-2014-movable-cranes' -- "$cur")) ;;
    validate|info|tensions|feasibility|bounds|offline|map|report|export) COMPREPLY=($(compgen -f -X '!*.json' -- "$cur") $(compgen -d -- "$cur")) ;;
  esac
}
complete -F _cablecell -o filenames cablecell
