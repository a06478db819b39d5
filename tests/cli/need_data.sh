#!/usr/bin/env bash
# need_data.sh PATH... -- COMMAND...: runs COMMAND if every PATH (outside
# data sets) exists; otherwise says which is missing and how to provide it,
# and exits 77, which the CLI tests declare as ctest's SKIP_RETURN_CODE.
set -u
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  if [ ! -e "$1" ]; then
    echo "SKIP: needs the outside data set $1, which is missing: configure with -DPTVK_SHARED_DATA_DIR=DIR" \
         "(or set PTVK_DATA=DIR before configuring) where DIR is the project's shared/data"
    exit 77
  fi
  shift
done
[ $# -gt 0 ] && shift
exec "$@"
