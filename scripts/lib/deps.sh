# shellcheck shell=bash
# fieldstar set-up library: source it, then call the fs_* functions.
#
#   source scripts/lib/deps.sh
#   fs_wasm_sdl2        # exports FS_SDL2_WASM_INCLUDE, FS_SDL2_WASM_LIB (+ fs_wasm_env)
#   fs_imgui_src        # exports FS_IMGUI_SRC
#
# Safe under `set -euo pipefail`. Every function is silent when there is
# nothing to do; when it does real work it prints one short line on stderr.
# Only Debian's apt and the npm registry are used. Caches live outside the
# work tree, in $(fs_cache_dir). See scripts/lib/README.md.

FS_SDL2_VERSION=2.26.5     # Debian bookworm's libsdl2
FS_IMGUI_VERSION=1.86      # Debian bookworm's imgui
FS__SDL2_RECIPE=1          # bump to force a rebuild of the cached wasm libSDL2.a
FS__APT_UPDATED=${FS__APT_UPDATED:-}

fs__say() { printf '%s\n' "$*" >&2; }

# Run a command as root (sudo -n when we are not root).
fs__root() {
  if [[ $(id -u) -eq 0 ]]; then "$@"; else sudo -n "$@"; fi
}

# fs_cache_dir: echo the per-machine cache folder (created).
fs_cache_dir() {
  local d="${FIELDSTAR_CACHE:-${HOME:-/root}/.cache/fieldstar}"
  mkdir -p "$d" || return 1
  printf '%s\n' "$d"
}

# Append a command's output to LOG; on failure print the log's tail.
fs__logged() {
  local log=$1; shift
  local what="$*"; what=${what/#fs__apt_env/apt-get}
  printf '\n=== %s: %s\n' "$(date '+%F %T')" "$what" >>"$log"
  "$@" >>"$log" 2>&1 </dev/null && return 0
  local rc=$?
  fs__say "fieldstar: failed (rc=$rc): $what  -- last lines of $log:"
  tail -n 25 "$log" >&2
  return "$rc"
}

fs__apt_env() {
  fs__root env DEBIAN_FRONTEND=noninteractive NEEDRESTART_MODE=a \
    apt-get -q -o DPkg::Lock::Timeout=900 -o Dpkg::Use-Pty=0 "$@"
}

# fs__apt_locked CMD...: runs CMD holding the machine-wide fieldstar apt lock, so two set-up runs
# at once (scripts/demo while scripts/test runs) take turns instead of one failing on apt's locks.
# Re-entrant within a shell; waits at most an hour.
FS__APT_LOCK_HELD=${FS__APT_LOCK_HELD:-}
fs__apt_locked() {
  [[ -n "$FS__APT_LOCK_HELD" ]] && { "$@"; return; }
  local lock=/var/lock/fieldstar-apt.lock fd rc=0
  # /var/lock is world-writable on Debian; elsewhere fall back to the per-user cache.
  [[ -e "$lock" ]] || (umask 000 && : >>"$lock") 2>/dev/null || lock="$(fs_cache_dir)/apt.lock"
  # (The braces keep exec's 2>/dev/null from redirecting the shell's own stderr.)
  { exec {fd}<>"$lock"; } 2>/dev/null || { exec {fd}<"$lock"; } 2>/dev/null ||
    { fs__say "fieldstar: cannot open $lock"; return 1; }
  if ! flock -n "$fd"; then
    fs__say "waiting for another fieldstar set-up run (apt lock $lock)"
    flock -w 3600 "$fd" || { exec {fd}>&-; fs__say "fieldstar: $lock still held after an hour"; return 1; }
  fi
  FS__APT_LOCK_HELD=1
  "$@" || rc=$?
  FS__APT_LOCK_HELD=
  exec {fd}>&-
  return "$rc"
}

# fs__apt_run LOG ARGS...: apt-get ARGS, logged; while another apt (not ours) holds apt's own locks,
# retry every 5 s for up to 15 min: apt-get update does not honour DPkg::Lock::Timeout for
# /var/lib/apt/lists/lock (checked with apt 2.6.1), it fails at once with "Could not get lock".
fs__apt_run() {
  local log=$1; shift
  local attempt out rc
  out=$(mktemp) || return 1
  for ((attempt = 1; attempt <= 180; attempt++)); do
    rc=0
    fs__logged "$out" fs__apt_env "$@" 2>/dev/null || rc=$?
    cat "$out" >>"$log"
    if ((rc == 0)); then rm -f "$out"; return 0; fi
    grep -qE 'Could not get lock|Unable to lock|Unable to acquire the dpkg frontend lock' "$out" || break
    ((attempt == 1)) && fs__say "waiting for apt's lock (held by another program)"
    : >"$out"
    sleep 5
  done
  fs__say "fieldstar: failed (rc=$rc): apt-get $*  -- last lines of $log:"
  tail -n 25 "$log" >&2
  rm -f "$out"
  return "$rc"
}

# apt-get update, at most once per shell (FORCE=1 after a sources change).
fs__apt_update() {
  [[ -n "$FS__APT_UPDATED" && "${1:-}" != force ]] && return 0
  local log; log="$(fs_cache_dir)/apt.log" || return 1
  fs__apt_locked fs__apt_run "$log" update || return 1
  FS__APT_UPDATED=1
}

fs__pkg_installed() {
  [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null || true)" == "install ok installed" ]]
}

# fs_apt_ensure PKG...: install the Debian packages that are missing.
fs_apt_ensure() {
  local p missing=()
  for p in "$@"; do fs__pkg_installed "$p" || missing+=("$p"); done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  fs__apt_locked fs__apt_install "${missing[@]}"
}

# Under the lock: what is still missing (another run may have installed it meanwhile).
fs__apt_install() {
  local p missing=()
  for p in "$@"; do fs__pkg_installed "$p" || missing+=("$p"); done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  local log; log="$(fs_cache_dir)/apt.log" || return 1
  fs__say "installing: ${missing[*]}"
  fs__apt_update || return 1
  fs__apt_run "$log" install -y "${missing[@]}" || return 1
  for p in "${missing[@]}"; do
    fs__pkg_installed "$p" || { fs__say "fieldstar: $p still not installed, see $log"; return 1; }
  done
}

# Make sure apt has a deb-src entry for Debian (mirrors the deb entries of
# /etc/apt/sources.list.d/debian.sources) and source indexes for PKG.
fs__apt_src_ready() {
  fs_apt_ensure dpkg-dev || return 1
  if apt-cache showsrc "$1" 2>/dev/null | grep -q '^Package:'; then return 0; fi
  fs__apt_locked fs__apt_src_add "$1"
}

# Under the lock: the deb-src entry and the source indexes.
fs__apt_src_add() {
  local pkg=$1
  if apt-cache showsrc "$pkg" 2>/dev/null | grep -q '^Package:'; then return 0; fi
  local have=0 f src=
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -r "$f" ]] && grep -qE '^[[:space:]]*deb-src[[:space:]]' "$f" && have=1
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -r "$f" ]] && grep -qiE '^[[:space:]]*Types:.*\bdeb-src\b' "$f" && have=1
  done
  if [[ $have -eq 0 ]]; then
    src=/etc/apt/sources.list.d/debian.sources
    local dst=/etc/apt/sources.list.d/fieldstar-deb-src.sources
    if [[ ! -r "$src" ]]; then
      # One-line format only (e.g. a debootstrap'ed system): mirror the "deb" lines.
      local lines
      lines=$(cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null |
              sed -n 's/^[[:space:]]*deb[[:space:]]/deb-src /p')
      if [[ -z "$lines" ]]; then
        fs__say "fieldstar: no deb-src entry and no deb entry to derive one from"; return 1
      fi
      printf '%s\n' "$lines" | fs__root tee /etc/apt/sources.list.d/fieldstar-deb-src.list >/dev/null ||
        return 1
      src=""
    fi
  fi
  if [[ $have -eq 0 && -n "$src" ]]; then
    # Every stanza whose Types has "deb": same URIs/Suites/Components/Signed-By.
    local tmp; tmp=$(mktemp) || return 1
    awk 'BEGIN{RS=""; ORS="\n\n"}
         { isdeb=0; out="";
           n=split($0, L, "\n");
           for (i=1;i<=n;i++) {
             if (L[i] ~ /^[[:space:]]*#/) continue;
             if (L[i] ~ /^[[:space:]]*Types:/) {
               if (L[i] ~ /[[:space:]]deb([[:space:]]|$)/) isdeb=1;
               L[i]="Types: deb-src";
             }
             out=out L[i] "\n";
           }
           if (isdeb) { sub(/\n$/, "", out); print out } }' "$src" >"$tmp"
    if [[ ! -s "$tmp" ]]; then rm -f "$tmp"; fs__say "fieldstar: no deb stanza in $src"; return 1; fi
    fs__root install -m 0644 "$tmp" "$dst" || { rm -f "$tmp"; return 1; }
    rm -f "$tmp"
  fi
  fs__apt_update force || return 1
  apt-cache showsrc "$pkg" 2>/dev/null | grep -q '^Package:' || {
    fs__say "fieldstar: apt knows no source package $pkg"; return 1; }
}

# fs__apt_source PKG DIR: `apt-get source PKG` into DIR (once); echoes the
# unpacked folder. GLOB selects it (e.g. 'libsdl2-2.26.5*').
fs__apt_source() {
  local pkg=$1 dir=$2 glob=$3 d
  mkdir -p "$dir" || return 1
  for d in "$dir"/$glob; do
    [[ -d "$d" && -f "$dir/.${pkg}.unpacked" ]] && { printf '%s\n' "$d"; return 0; }
  done
  fs__apt_src_ready "$pkg" || return 1
  local log; log="$(fs_cache_dir)/apt.log"
  fs__say "fetching source: $pkg (apt-get source, once)"
  rm -rf "${dir:?}"/$glob "$dir/.${pkg}.unpacked"
  # As root apt warns that _apt cannot write DIR ("unsandboxed"): harmless.
  (cd "$dir" && fs__logged "$log" apt-get -q source "$pkg") || return 1
  for d in "$dir"/$glob; do
    if [[ -d "$d" ]]; then : >"$dir/.${pkg}.unpacked"; printf '%s\n' "$d"; return 0; fi
  done
  fs__say "fieldstar: apt-get source $pkg gave no $dir/$glob"
  return 1
}

# fs_wasm_env: emscripten usable non-interactively (NODE_PATH; smoke-tested once).
fs_wasm_env() {
  fs_apt_ensure emscripten dpkg-dev nodejs node-acorn python3 || return 1
  # Quirk 1: Debian's acorn lives in /usr/share/nodejs, which the machine's
  # node (nodesource build) does not search.
  case ":${NODE_PATH:-}:" in
    *:/usr/share/nodejs:*) ;;
    *) export NODE_PATH="/usr/share/nodejs${NODE_PATH:+:$NODE_PATH}" ;;
  esac
  # /usr/bin/em++ etc. run "${EMSDK_PYTHON:-python3}" from PATH; here that is a pyenv
  # shim (extra bash + a second Python), which doubles em++'s start-up time. Use
  # Debian's python3, the one the package is built for.
  [[ -n "${EMSDK_PYTHON:-}" ]] || export EMSDK_PYTHON=/usr/bin/python3
  # Debian's cache (/usr/share/emscripten/cache) is prebuilt with FROZEN_CACHE=True:
  # em++ never builds into it nor takes its lock, so it works read-only, as root or
  # not, and EM_CACHE needs no setting (checked on emscripten 3.1.6).
  # One-time smoke test per emscripten version: compile + run hello world.
  local ver stamp
  ver=$(cat /usr/share/emscripten/emscripten-version.txt 2>/dev/null || echo unknown)
  ver=${ver//\"/}
  stamp="$(fs_cache_dir)/stamps/emcc-ok-${ver}-$(id -u)"
  [[ -f "$stamp" ]] && return 0
  local t; t=$(mktemp -d) || return 1
  printf '#include <cstdio>\nint main(){std::puts("fs-emcc-ok");}\n' >"$t/hello.cpp"
  local log; log="$(fs_cache_dir)/emcc-check.log"
  if fs__logged "$log" em++ -O2 "$t/hello.cpp" -o "$t/hello.js" &&
     [[ "$(node --no-experimental-fetch "$t/hello.js" 2>>"$log")" == fs-emcc-ok ]]; then
    mkdir -p "${stamp%/*}" && : >"$stamp"
    rm -rf "$t"
    return 0
  fi
  fs__say "fieldstar: em++ smoke test failed, see $log (build dir $t)"
  return 1
}

# fs_wasm_sdl2: libSDL2.a for wasm from Debian's source, built once.
fs_wasm_sdl2() {
  fs_wasm_env || return 1
  local cache; cache="$(fs_cache_dir)" || return 1
  local pfx="$cache/wasm/sdl2-${FS_SDL2_VERSION}"
  local stamp="$pfx/.built-r${FS__SDL2_RECIPE}"
  if [[ -f "$stamp" && -f "$pfx/lib/libSDL2.a" ]]; then
    export FS_SDL2_WASM_INCLUDE="$pfx/include/SDL2" FS_SDL2_WASM_LIB="$pfx/lib/libSDL2.a"
    return 0
  fi
  local srcdir
  srcdir=$(fs__apt_source libsdl2 "$cache/src" "libsdl2-${FS_SDL2_VERSION}*") || return 1
  local got; got=$(awk '/#define SDL_(MAJOR_VERSION|MINOR_VERSION|PATCHLEVEL)[ \t]/{v=v (v?".":"") $3}
      END{print v}' "$srcdir/include/SDL_version.h" 2>/dev/null)
  [[ "$got" == "$FS_SDL2_VERSION" ]] || {
    fs__say "fieldstar: $srcdir is not SDL ${FS_SDL2_VERSION}"; return 1; }
  fs__say "building SDL2 ${FS_SDL2_VERSION} for wasm (once per machine, ~30-60 s)"
  local log="$cache/sdl2-wasm-build.log" b="$pfx.tmp"
  rm -rf "$b"; mkdir -p "$b/obj" || return 1
  : >"$log"
  # File list: emscripten's own port recipe + thread/generic + whole folders.
  local ports=/usr/share/emscripten/tools/ports/sdl2.py
  (
    /usr/bin/python3 - "$ports" <<'PY' || exit 1
import re, sys
t = open(sys.argv[1]).read()
m = re.search(r"srcs\s*=\s*'''(.*?)'''", t, re.S)
if not m:
    sys.exit("no srcs in " + sys.argv[1])
print("\n".join(m.group(1).split()))
PY
    (cd "$srcdir/src" && ls -1 thread/generic/*.c ./*.c events/*.c video/*.c \
        joystick/*.c render/*.c stdlib/*.c | sed 's|^\./||')
  ) >"$b/list.all" 2>>"$log" || { fs__say "fieldstar: SDL2 file list failed, see $log"; return 1; }
  local f n=0
  sort -u "$b/list.all" | while read -r f; do
    if [[ -f "$srcdir/src/$f" ]]; then printf '%s\n' "$f"
    else printf 'skip (not in %s): %s\n' "$FS_SDL2_VERSION" "$f" >>"$log"; fi
  done >"$b/list"
  n=$(wc -l <"$b/list")
  printf 'compiling %s files\n' "$n" >>"$log"
  local jobs; jobs=$(nproc 2>/dev/null || echo 2)
  # Mirror the tree in obj/ so same-named files in different folders differ.
  (cd "$srcdir/src" && sed 's|/[^/]*$||; /\.c$/d' "$b/list" | sort -u |
      while read -r f; do mkdir -p "$b/obj/$f"; done)
  if ! (cd "$srcdir/src" && SRC="$srcdir" OBJ="$b/obj" xargs -P "$jobs" -n 1 \
        sh -c 'emcc -c "$1" -o "$OBJ/$1.o" -I"$SRC/include" -O2 -w' sh \
        <"$b/list" >>"$log" 2>&1); then
    fs__say "fieldstar: SDL2 wasm compile failed -- last lines of $log:"
    tail -n 25 "$log" >&2; return 1
  fi
  mkdir -p "$b/lib" "$b/include/SDL2" || return 1
  (cd "$b/obj" && find . -name '*.o' | sort >"$b/objs" &&
     xargs emar rcs "$b/lib/libSDL2.a" <"$b/objs") >>"$log" 2>&1 || {
    fs__say "fieldstar: emar failed, see $log"; return 1; }
  cp "$srcdir"/include/*.h "$b/include/SDL2/" || return 1
  rm -rf "$b/obj" "$b/objs" "$b/list.all"
  rm -rf "$pfx" && mv "$b" "$pfx" || return 1
  printf 'SDL2 %s from %s, %s objects, emscripten %s\n' "$FS_SDL2_VERSION" "$srcdir" "$n" \
    "$(cat /usr/share/emscripten/emscripten-version.txt 2>/dev/null)" >"$stamp"
  export FS_SDL2_WASM_INCLUDE="$pfx/include/SDL2" FS_SDL2_WASM_LIB="$pfx/lib/libSDL2.a"
}

# fs_imgui_src: Dear ImGui 1.86 sources from Debian, unpacked once.
fs_imgui_src() {
  local cache; cache="$(fs_cache_dir)" || return 1
  local d
  d=$(fs__apt_source imgui "$cache/src" "imgui-${FS_IMGUI_VERSION}*") || return 1
  local f
  for f in imgui.cpp imgui_draw.cpp imgui_tables.cpp imgui_widgets.cpp \
           backends/imgui_impl_sdl.cpp backends/imgui_impl_opengl3.cpp; do
    [[ -f "$d/$f" ]] || { fs__say "fieldstar: $d has no $f"; return 1; }
  done
  export FS_IMGUI_SRC="$d"
}

# fs_node_modules DIR PKG...: npm install the missing PKGs into DIR.
fs_node_modules() {
  local dir=$1; shift
  local p name missing=()
  for p in "$@"; do
    if [[ $p == @* ]]; then name="${p:1}"; name="@${name%%@*}"; else name="${p%%@*}"; fi
    [[ -f "$dir/node_modules/$name/package.json" ]] || missing+=("$p")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  command -v npm >/dev/null 2>&1 || fs_apt_ensure npm || return 1
  mkdir -p "$dir" || return 1
  local log; log="$(fs_cache_dir)/npm.log" || return 1
  fs__say "installing: ${missing[*]} (npm, into $dir)"
  if ! (cd "$dir" && fs__logged "$log" env PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 \
      npm_config_update_notifier=false npm install --no-audit --no-fund --silent "${missing[@]}"); then
    # --silent hides npm's own error text; its debug log has it.
    local nlog; nlog=$(ls -t "${npm_config_cache:-${HOME:-/root}/.npm}"/_logs/*-debug-*.log 2>/dev/null | head -n 1)
    [[ -n "$nlog" ]] && { fs__say "npm debug log $nlog:"; grep -E ' (error|verbose stack) ' "$nlog" | tail -n 8 >&2; }
    return 1
  fi
}
