#!/usr/bin/env bash
# Functions longer than 150 lines and files longer than 1,000 lines in Filters, Apps and Plugin
# (the limits the project keeps), measured with Universal Ctags (--fields=+ne: start and end
# line of each function, lambdas inside a function count towards it).
#   bash scripts/code-size.sh            the violations; exit 1 when there is any
#   bash scripts/code-size.sh --top N    the N longest functions, whatever their length
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
max_function=150
max_file=1000
files=$(find Filters Apps Plugin -name '*.cpp' -o -name '*.cxx' -o -name '*.h' | sort)
lengths=$(ctags --languages=C++ --kinds-C++=f --fields=+ne -x --_xformat='%{end} %{line} %N %F' $files |
  awk '$1 ~ /^[0-9]+$/ { print $1 - $2 + 1, $4 ":" $2, $3 }' | sort -rn)
if [ "${1:-}" = "--top" ]; then
  echo "$lengths" | head -n "${2:-20}"
  exit 0
fi
status=0
long=$(echo "$lengths" | awk -v max="$max_function" '$1 > max')
if [ -n "$long" ]; then
  echo "functions over $max_function lines (lines, where, name):"
  echo "$long"
  status=1
fi
big=$(wc -l $files | awk -v max="$max_file" '$2 != "total" && $1 > max { print $1, $2 }')
if [ -n "$big" ]; then
  echo "files over $max_file lines:"
  echo "$big"
  status=1
fi
[ $status -eq 0 ] && echo "no function over $max_function lines, no file over $max_file lines"
exit $status
