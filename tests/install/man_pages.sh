#!/bin/sh
# install/man-pages: the manual pages that `cmake --install` puts in share/man/man1 of a
# temporary prefix, one per tool, are the ones `man TOOL` finds with MANPATH at the prefix; each
# renders without a warning and has the sections of LLVM's CommandGuide (and HISTORY), and no others.
#   man_pages.sh CMAKE BUILD_DIR TOOL...
set -eu
cmake=$1 build=$2
shift 2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cmake" --install "$build" --prefix "$work/prefix" --component man >"$work/log" 2>&1 ||
    { cat "$work/log" >&2; exit 1; }

# UTF-8: the pages hold °, ², δ. No seccomp sandbox around groff: some containers refuse it.
export MANPATH="$work/prefix/share/man" LC_ALL=C.UTF-8 MANWIDTH=80 MAN_DISABLE_SECCOMP=1
sections="NAME,SYNOPSIS,DESCRIPTION,OPTIONS,EXIT STATUS,EXAMPLES,SEE ALSO,"
# A page whose command line changed in a way that breaks scripts says so in HISTORY, which
# man-pages(7) puts before EXAMPLES.
with_history="NAME,SYNOPSIS,DESCRIPTION,OPTIONS,EXIT STATUS,HISTORY,EXAMPLES,SEE ALSO,"
failed=0
for tool in "$@"; do
    page=$(man -w "$tool" 2>&1) || true
    if [ "$page" != "$MANPATH/man1/$tool.1" ]; then
        echo "man-pages: man -w $tool gives '$page', not $MANPATH/man1/$tool.1" >&2
        failed=1
        continue
    fi
    if ! man --warnings "$tool" >"$work/$tool.txt" 2>"$work/$tool.err" || [ -s "$work/$tool.err" ]; then
        echo "man-pages: man $tool:" >&2
        cat "$work/$tool.err" >&2
        failed=1
    fi
    # The headings, between the page's header and footer lines, in man-pages(7)'s order (exit
    # status before examples). Any other would be an include file's line that help2man took
    # for a section (one starting with '[').
    headings=$(sed '1d;$d' "$work/$tool.txt" | grep '^[^ ]' | tr '\n' ',')
    if [ "$headings" != "$sections" ] && [ "$headings" != "$with_history" ]; then
        echo "man-pages: $tool.1 has the sections $headings not $sections" >&2
        failed=1
    fi
done
[ "$failed" = 0 ] && echo "man-pages: $# pages, each with the sections $sections"
exit "$failed"
