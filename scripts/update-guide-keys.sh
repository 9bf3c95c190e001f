#!/usr/bin/env bash
# update-guide-keys.sh SILO [GUIDE]: writes `SILO run --list-keys` (every scene key of the built-in default
# scene, with its help) between the <!-- keys:begin --> and <!-- keys:end --> markers of docs/guide.md.
# With --check as the third argument it only compares (the test guide_keys_current) and fails on a difference.
set -euo pipefail
silo="$1"; guide="${2:-$(cd "$(dirname "$0")/.." && pwd)/docs/guide.md}"; mode="${3:-write}"
keys="$(mktemp)"; trap 'rm -f "$keys" "$keys.new"' EXIT
{ echo '```toml'; "$silo" run --list-keys; echo '```'; } > "$keys"
/usr/bin/python3 - "$guide" "$keys" "$mode" <<'PY'
import sys
guide, keys, mode = sys.argv[1], sys.argv[2], sys.argv[3]
text = open(guide).read()
begin, end = "<!-- keys:begin -->\n", "<!-- keys:end -->"
i, j = text.index(begin) + len(begin), text.index(end)
block = open(keys).read()
if mode == "--check":
    if text[i:j] != block:
        sys.exit(f"{guide}: the key block differs from `silo run --list-keys`; run scripts/update-guide-keys.sh")
    print(f"{guide}: the key block is current ({block.count(' = ')} keys)")
else:
    open(guide, "w").write(text[:i] + block + text[j:])
    print(f"{guide}: key block written ({block.count(' = ')} keys)")
PY
