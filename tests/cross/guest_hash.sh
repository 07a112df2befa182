#!/bin/sh
# In the QEMU system guest (tests/sil/vcan/run_vcan.sh; emulated CPU qemu64:
# SSE2, no FMA, no AVX): the hash table's campaigns, written under
# $SYNCARM_OUT. $1: syncarm-mc of the default build; the rest: campaign_args.
mc=$1
shift
exec "$(dirname "$0")/run_campaigns.sh" "$SYNCARM_OUT/guest" "$@" -- "$mc"
