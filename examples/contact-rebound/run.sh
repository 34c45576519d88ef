#!/usr/bin/env bash
# ./dsph run contact-rebound: an elastic steel disc (radius 5 mm) at 5 m/s onto a free
# aluminium plate (30 x 10 mm), 2D, far below yield, with the bonded interface (the
# default) and with `contact yes`; interface dsph, density continuity, viscosity 0.1 0,
# artificial stress 0.3, fix dsph's stable step.  Writes rebound.md and rebound.png.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
: "${DSPH_ROOT:?set DSPH_ROOT to the project root}"
: "${DSPH_OUT:?set DSPH_OUT to the output folder}"
cd "$DSPH_OUT"
for contact in no yes; do
  echo "disc on plate, contact $contact"
  "$DSPH_ROOT/dsph" lmp -screen none -in "$here/in.disc-plate" -var t_end 150e-6 \
    -var extra "viscosity 0.1 0.0 artificial_stress 0.3 contact $contact" -log "disc-contact-$contact.log" \
    > /dev/null 2>&1 || echo "  (stopped with an error, see disc-contact-$contact.log)"
done
/usr/bin/python3 "$here/rebound.py" "$DSPH_OUT" disc-contact-no.log disc-contact-yes.log
