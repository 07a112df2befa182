# The SIL benchmark is a script (two processes over DDS): bench_sil.sh.
# It needs syncarm-sil, syncarm-fsw and syncarm-sim built; nothing to build here.
