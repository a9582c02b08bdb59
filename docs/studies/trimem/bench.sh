#!/bin/bash
# Interleaved benchmark: trimem (capped 2000 it.) and erythro, single-threaded.
set -u
B=/work/trimem-bench; E=/work/tools/erythro-cur-35f82d9
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 PYTHONPATH=/work/trimem-build/pkg
mkdir -p $B/runs; LOG=$B/runs/loads.txt
trimem_run () {  # $1 tag  $2 conf
  d=$B/runs/$1; rm -rf $d; mkdir -p $d
  sed "s#/work/trimem-bench/trimem-out/#$d/#" $2 > $d/conf.conf
  echo "$1 start $(uptime)" >> $LOG
  /usr/bin/time -v -o $d/time.txt /usr/bin/python3 $B/run_trimem.py $d/conf.conf > $d/stdout.txt 2>&1
  echo "$1 end   $(uptime)" >> $LOG
}
erythro_run () {  # $1 tag, rest: extra args
  t=$1; shift; d=$B/runs/$t; rm -rf $d; mkdir -p $d
  echo "$t start $(uptime)" >> $LOG
  /usr/bin/time -v -o $d/time.txt $E --threads 1 rest --preset T3.3 --n 2562 --start sphere --quiet --out $d/out "$@" > $d/stdout.txt 2>&1
  echo "$t end   $(uptime)" >> $LOG
}
erythro_round () {
  erythro_run ery_default_r$1
  erythro_run ery_coarseoff_r$1 --coarse-start off
  if [ $1 = 1 ]; then
    erythro_run ery_lbfgs_r$1 --minimizer lbfgs
    erythro_run ery_lbfgs_coarseoff_r$1 --minimizer lbfgs --coarse-start off
    erythro_run ery_newton_r$1 --minimizer newton
  fi
}
trimem_run trimem_cap2000_r1 $B/trimem_sphere_v06.conf
erythro_round 1
trimem_run trimem_cap2000_r2 $B/trimem_sphere_v06.conf
erythro_round 2
erythro_round 3
echo ALLDONE >> $LOG
