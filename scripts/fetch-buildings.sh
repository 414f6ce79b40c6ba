#!/usr/bin/env bash
# Materialises the development buildings' images and the c270_2 video from their public
# repositories (resources/buildings/manifest.tsv: repository, commit, path, md5, destination),
# checking each file's md5. None of them is ever committed here (no licence, or attribution we
# do not carry): they live outside the checkout, in LINTEL_BUILDINGS (default ../buildings).
#   scripts/fetch-buildings.sh [DEST]
# A repository is read from a bare copy in LINTEL_MIRROR (OWNER+NAME/repo, as the search
# tool's fetch leaves it, or OWNER/NAME.git), else cloned from GitHub into DEST/.git-OWNER+NAME.
set -euo pipefail
cd "$(dirname "$0")/.."
dest="${1:-${LINTEL_BUILDINGS:-$(cd .. && pwd)/buildings}}"
mirror="${LINTEL_MIRROR:-/work/.mirror}"
manifest=resources/buildings/manifest.tsv
mkdir -p "$dest"

git_dir_of() {
  local repo="$1" key="${1/\//+}"
  for d in "$mirror/$key/repo" "$mirror/$repo.git" "$dest/.git-$key"; do
    [ -d "$d" ] && { echo "$d"; return; }
  done
  echo "fetch-buildings: cloning https://github.com/$repo (no copy in $mirror)" >&2
  git clone --quiet --bare "https://github.com/$repo" "$dest/.git-$key" >&2
  echo "$dest/.git-$key"
}

declare -A dirs
made=0 kept=0 failed=0
while IFS=$'\t' read -r repo commit path md5 out; do
  [ -z "$repo" ] || [ "${repo:0:1}" = "#" ] && continue
  target="$dest/$out"
  if [ -f "$target" ] && [ "$(md5sum "$target" | cut -d' ' -f1)" = "$md5" ]; then
    kept=$((kept + 1))
    continue
  fi
  [ -n "${dirs[$repo]:-}" ] || dirs[$repo]="$(git_dir_of "$repo")"
  mkdir -p "$(dirname "$target")"
  if git --git-dir="${dirs[$repo]}" show "$commit:$path" >"$target.part" 2>/dev/null &&
    [ "$(md5sum "$target.part" | cut -d' ' -f1)" = "$md5" ]; then
    mv "$target.part" "$target"
    made=$((made + 1))
  else
    rm -f "$target.part"
    echo "fetch-buildings: $repo $commit:$path did not give md5 $md5" >&2
    failed=$((failed + 1))
  fi
done <"$manifest"
echo "fetch-buildings: $made files written, $kept already there, $failed failed, in $dest" >&2
[ "$failed" -eq 0 ]
