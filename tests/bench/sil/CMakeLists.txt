# The SIL benchmark is a script (the SIL processes over DDS and over CAN): bench_sil.sh.
# It needs syncarm-sil, syncarm-fsw, syncarm-sim and syncarm-bridge built; nothing to build here.
