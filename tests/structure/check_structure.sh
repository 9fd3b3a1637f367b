#!/usr/bin/env bash
# The house's structure rules (docs/architecture.md, "The house"), checked on the sources:
#  1. no header in libsph/include/sph/core/ includes another floor (core holds no physics);
#  2. nothing in libsph/ includes anything from apps/, and the library reads no environment
#     variable (test hooks are injected by the apps through the driver);
#  3. no C++ source over 600 lines, except the files listed below, each held to its present length
#     until it is split (the list only shrinks);
#  4. the logic the apps share is written once: one step loop (the driver), one table printer,
#     one binned front detector.
#   check_structure.sh SOURCE_DIR
set -u
src=$1
cd "$src" || exit 1
fail=0

bad=$(grep -n '#include <sph/' libsph/include/sph/core/*.hpp | grep -v '#include <sph/core/')
[ -z "$bad" ] || { echo "FAIL core/ includes another floor:"; echo "$bad"; fail=1; }

bad=$(grep -rn -E '#include +"[^"]*apps/|#include +"\.\./\.\./apps|#include <apps/' libsph)
[ -z "$bad" ] || { echo "FAIL libsph includes apps/:"; echo "$bad"; fail=1; }

# No test hooks or settings read from the environment in the library (apps inject them).
bad=$(grep -rn 'getenv' libsph)
[ -z "$bad" ] || { echo "FAIL libsph reads the environment:"; echo "$bad"; fail=1; }

# Files over the limit, with the length they may not exceed.
declare -A allowed=()  # empty since 2026-12-24: every file split
while read -r n f; do
  [ "$f" = total ] && continue
  if [ "$n" -gt 600 ]; then
    cap=${allowed[$f]:-}
    if [ -z "$cap" ]; then
      echo "FAIL $f has $n lines (over 600): split it by job"; fail=1
    elif [ "$n" -gt "$cap" ]; then
      echo "FAIL $f has $n lines, more than its $cap while it waits to be split"; fail=1
    fi
  fi
done < <(find libsph apps tests benchmarks examples -name '*.cpp' -o -name '*.hpp' 2>/dev/null |
  LC_ALL=C sort | xargs wc -l)

# One step loop: only the driver steps a Simulation in the library and the apps.
bad=$(grep -rn -E '\bsim(ulation)?\.step\(' libsph apps | grep -v '^libsph/include/sph/scene/driver.hpp:')
[ -z "$bad" ] || { echo "FAIL a step loop outside sph/scene/driver.hpp:"; echo "$bad"; fail=1; }
# One table printer: the column widths are computed in apps/common/table.hpp only.
bad=$(grep -rln 'w\[c\] = std::max\|w\[k\] = std::max' apps | grep -v '^apps/common/table.hpp$')
[ -z "$bad" ] || { echo "FAIL a table printer outside apps/common/table.hpp: $bad"; fail=1; }
# One binned front detector: sph::scan_front (sph/diag/front.hpp).
bad=$(grep -rln 'occupied\[' libsph apps | grep -v '^libsph/include/sph/diag/front.hpp$')
[ -z "$bad" ] || { echo "FAIL a front detector outside sph/diag/front.hpp: $bad"; fail=1; }

[ $fail -eq 0 ] && echo "ok structure: core free of physics, no apps/ or getenv in libsph, files within 600 lines (none listed to split), one driver, one table printer, one front detector"
exit $fail
