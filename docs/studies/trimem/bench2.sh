#!/bin/bash
# Second batch: remaining repetitions of the explicit --minimizer lbfgs configurations
# and newton, interleaved with a second trimem run to its own stopping criterion.
set -u
B=/work/trimem-bench; E=/work/tools/erythro-cur-35f82d9
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 PYTHONPATH=/work/trimem-build/pkg
LOG=$B/runs/loads.txt
erythro_run () {
  t=$1; shift; d=$B/runs/$t; rm -rf $d; mkdir -p $d
  echo "$t start $(uptime)" >> $LOG
  /usr/bin/time -v -o $d/time.txt $E --threads 1 rest --preset T3.3 --n 2562 --start sphere --quiet --out $d/out "$@" > $d/stdout.txt 2>&1
  echo "$t end   $(uptime)" >> $LOG
}
erythro_run ery_lbfgs_r2 --minimizer lbfgs
erythro_run ery_lbfgs_coarseoff_r2 --minimizer lbfgs --coarse-start off
erythro_run ery_newton_r2 --minimizer newton
d=$B/runs/trimem_conv_r2; rm -rf $d; mkdir -p $d
sed "s#/work/trimem-bench/trimem-out/#$d/#" $B/trimem_sphere_v06_conv.conf > $d/conf.conf
echo "trimem_conv_r2 start $(uptime)" >> $LOG
timeout 1000 /usr/bin/time -v -o $d/time.txt /usr/bin/python3 $B/run_trimem.py $d/conf.conf > $d/stdout.txt 2>&1
echo "trimem_conv_r2 end rc=$? $(uptime)" >> $LOG
erythro_run ery_lbfgs_r3 --minimizer lbfgs
erythro_run ery_lbfgs_coarseoff_r3 --minimizer lbfgs --coarse-start off
erythro_run ery_newton_r3 --minimizer newton
erythro_run ery_default_r4
erythro_run ery_coarseoff_r4 --coarse-start off
echo BATCH2DONE >> $LOG
