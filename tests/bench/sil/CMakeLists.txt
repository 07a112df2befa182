# The SIL benchmarks are scripts (the SIL processes over DDS and over CAN): bench_sil.sh, and ab_sil.py
# It needs syncarm-sil, syncarm-fsw, syncarm-sim and syncarm-bridge built; nothing to build here.
