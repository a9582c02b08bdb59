#!/bin/bash
# trimem to its own convergence (maxiter 100000; scipy L-BFGS-B defaults otherwise,
# incl. maxfun=15000), killed after 1000 s wall if still running. Then erythro once more.
B=/work/trimem-bench; E=/work/tools/erythro-cur-35f82d9
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1 PYTHONPATH=/work/trimem-build/pkg
LOG=$B/runs/loads.txt
d=$B/runs/trimem_conv; rm -rf $d; mkdir -p $d
sed "s#/work/trimem-bench/trimem-out/#$d/#" $B/trimem_sphere_v06_conv.conf > $d/conf.conf
echo "trimem_conv start $(uptime)" >> $LOG
timeout 1000 /usr/bin/time -v -o $d/time.txt /usr/bin/python3 $B/run_trimem.py $d/conf.conf > $d/stdout.txt 2>&1
echo "trimem_conv end rc=$? $(uptime)" >> $LOG
echo CONVDONE >> $LOG
