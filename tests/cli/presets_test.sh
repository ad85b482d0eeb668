#!/usr/bin/env bash
# The gvd presets from the command line: `gvdx config` shows every policy as a nested section
# with its documentation, gvd-paper has them all off, and a gvd-paper run records its preset and
# uses only the paper's three strategies.
# usage: presets_test.sh path/to/gvdx
set -u
G="$1"
source "$(dirname "$0")/check.sh"
"$G" config > "$T/config.yaml" || { echo "FAIL: gvdx config"; exit 1; }
policies="observed_goal standability approach blacklist path_limits pockets passing_pockets departure_pockets
          goal_keeping global_pockets fallback view_poses last_look finish"
python3 - "$T/config.yaml" $policies > "$T/sections" <<'PY' || fail=$((fail + 1))
import sys
lines = open(sys.argv[1]).read().splitlines()
def section(path):
    """The lines of a nested YAML section (two spaces an indent level) and its comment line."""
    depth, start = 0, 0
    for key in path:
        for i in range(start, len(lines)):
            if lines[i] == '  ' * depth + key + ':':
                start, depth = i + 1, depth + 1
                break
        else:
            return None, None
    body = []
    for l in lines[start:]:
        if l.strip() and not l.startswith('  ' * depth): break
        body.append(l)
    return lines[start - 2], body
for preset, expect in (('gvd', None), ('gvd_paper', 'false')):
    for p in sys.argv[2:]:
        doc, body = section(['explorer', preset, p])
        if body is None: print(f'missing explorer.{preset}.{p}'); sys.exit(1)
        if not doc.strip().startswith('#'): print(f'explorer.{preset}.{p} has no documentation'); sys.exit(1)
        enabled = [l for l in body if l.strip().startswith('enabled:')]
        if not enabled or '#' not in enabled[0]: print(f'explorer.{preset}.{p}.enabled undocumented'); sys.exit(1)
        if expect and enabled[0].split()[1] != expect: print(f'explorer.{preset}.{p} is on'); sys.exit(1)
print('ok')
PY
check "every policy is a documented section, all off in gvd_paper ($(cat "$T/sections"))" grep -qx ok "$T/sections"
"$G" explore --env env-1 --method gvd-paper --deterministic --out "$T/paper" --quiet
check "gvd-paper explores env-1" test -f "$T/paper/result.json"
check "result.json: method gvd, preset gvd-paper, only the paper's strategies" python3 -c "
import json, sys
r = json.load(open('$T/paper/result.json'))
sys.exit(not (r['method'] == 'gvd' and r['preset'] == 'gvd-paper' and r['strategies'] and
              set(r['strategies']) <= {'realtime_local', 'local', 'global'}))"
"$G" explore --env env-1 --method gvd-paper --set explorer.gvd_paper.gvd.engine=bogus \
     --out "$T/bad" --quiet 2> "$T/err"; rc=$?
check "a bad engine is exit 2 naming the key" test "$rc" = 2 -a -n "$(grep 'explorer.gvd_paper.gvd.engine' "$T/err")"
"$G" explore --env env-1 --set explorer.gvd.passing_pockets.enabled=maybe --out "$T/bad" \
     --quiet 2> "$T/err"; rc=$?
check "a non-boolean enabled is exit 2 naming the key" test "$rc" = 2 -a -n "$(grep 'passing_pockets.enabled' "$T/err")"
check_summary
