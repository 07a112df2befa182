#!/usr/bin/env python3
"""Flight code stands alone (issue 13, STYLE 7a): every #include of the files
under fsw/ names fsw/ itself or a header of what fsw/ may depend on.

    toolchain/checks/check_layering.py [FSW_DIR]     (default: this repo's fsw/)

Allowed:
  #include "..."  a file under fsw/ (written "fsw/..." or relative to the
                  including file), or the header idlc generates from an IDL
                  file under fsw/ (e.g. "syncarm.h" from fsw/io/idl/syncarm.idl);
  #include <...>  the C and C++ standard libraries, POSIX and Linux headers,
                  Eigen (<Eigen/...>), libsodium (<sodium.h>), Cyclone DDS
                  (<dds/...>), and the exceptions of FILE_EXCEPTIONS below.
Prints every violation as PATH:LINE (PATH relative to FSW_DIR's parent, so
it starts with fsw/) and exits 1 when there is one; 0 when there is none;
2 for a bad argument. Only the preprocessor's lines are read: comments and
strings elsewhere do not count.
"""
import os
import posixpath
import re
import sys

SOURCES = (".h", ".hh", ".hpp", ".hxx", ".c", ".cc", ".cpp", ".cxx", ".inl", ".ipp", ".idl")

CXX = set("""
algorithm any array atomic barrier bit bitset charconv chrono codecvt compare complex concepts
condition_variable coroutine deque exception execution expected filesystem format forward_list
fstream functional future initializer_list iomanip ios iosfwd iostream istream iterator latch
limits list locale map memory memory_resource mutex new numbers numeric optional ostream queue
random ranges ratio regex scoped_allocator semaphore set shared_mutex source_location span
spanstream sstream stack stacktrace stdexcept stop_token streambuf string string_view
syncstream system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set
utility valarray variant vector version
cassert cctype cerrno cfenv cfloat cinttypes climits clocale cmath csetjmp csignal cstdarg
cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype
""".split())

C_AND_POSIX = set("""
assert.h complex.h ctype.h errno.h fenv.h float.h inttypes.h iso646.h limits.h locale.h math.h
setjmp.h signal.h stdalign.h stdarg.h stdatomic.h stdbool.h stddef.h stdint.h stdio.h stdlib.h
stdnoreturn.h string.h tgmath.h threads.h time.h uchar.h wchar.h wctype.h
aio.h dirent.h dlfcn.h fcntl.h fnmatch.h glob.h grp.h ifaddrs.h libgen.h mqueue.h netdb.h
poll.h pthread.h pwd.h sched.h semaphore.h spawn.h strings.h syslog.h termios.h unistd.h
utime.h wordexp.h endian.h byteswap.h malloc.h features.h
sodium.h
""".split())

# Folders of system and allowed third-party headers: <prefix/...>.
PREFIXES = ("sys/", "linux/", "asm/", "net/", "netinet/", "arpa/", "bits/", "Eigen/", "dds/")

# The exceptions, each named with its reason: the URDF of the controller's model is
# parsed with Debian's tinyxml2 (SPEC §3), in the loader's two sources only
# (urdf_parse.cpp: its attribute parsers and the <collision> reader, issue 28).
FILE_EXCEPTIONS = {
    "fsw/model/urdf_loader.cpp": {"tinyxml2.h"},
    "fsw/model/urdf_parse.cpp": {"tinyxml2.h"},
}

INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]*)"|<([^>]*)>|(.*))')


def generated_headers(fsw_dir):
    """Headers idlc generates from the IDL files under fsw/ (name.idl -> name.h)."""
    out = set()
    for d, _, files in os.walk(fsw_dir):
        out.update(os.path.splitext(f)[0] + ".h" for f in files if f.endswith(".idl"))
    return out


def quoted_ok(name, rel, fsw_dir, generated):
    """A quoted include: under fsw/ (as "fsw/..." or relative), or generated from its IDL."""
    norm = posixpath.normpath(name)
    if norm.startswith("fsw/") and not name.startswith("/"):
        return True
    here = posixpath.dirname(rel)
    resolved = posixpath.normpath(posixpath.join(here, name))
    if resolved.startswith("fsw/") and os.path.exists(
            os.path.join(os.path.dirname(fsw_dir), resolved)):
        return True
    return name in generated


def angled_ok(name, rel):
    return (name in CXX or name in C_AND_POSIX or name.startswith(PREFIXES)
            or name in FILE_EXCEPTIONS.get(rel, ()))


def check_file(path, rel, fsw_dir, generated):
    """Violations of one file as (line, message)."""
    found = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            quoted, angled, other = m.groups()
            if quoted is not None:
                if not quoted_ok(quoted, rel, fsw_dir, generated):
                    found.append((n, f'#include "{quoted}" is outside fsw/'))
            elif angled is not None:
                if not angled_ok(angled, rel):
                    found.append((n, f"#include <{angled}> is not the standard library, POSIX, "
                                     "Eigen, sodium.h or dds/"))
            else:
                found.append((n, f"#include {other.strip()} cannot be checked (not a literal name)"))
    return found


def check(fsw_dir):
    """All violations under fsw_dir as 'PATH:LINE: message' lines, and the files read."""
    parent = os.path.dirname(fsw_dir)
    generated = generated_headers(fsw_dir)
    report, files = [], 0
    for d, dirs, names in os.walk(fsw_dir):
        dirs.sort()
        for name in sorted(names):
            if not name.endswith(SOURCES):
                continue
            path = os.path.join(d, name)
            rel = os.path.relpath(path, parent).replace(os.sep, "/")
            files += 1
            for n, msg in check_file(path, rel, fsw_dir, generated):
                report.append(f"{rel}:{n}: {msg}")
    return report, files


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.normpath(os.path.join(here, "..", "..", "fsw"))
    if len(argv) > 2 or (len(argv) == 2 and argv[1].startswith("-")):
        print("usage: check_layering.py [FSW_DIR]", file=sys.stderr)
        return 2
    fsw_dir = os.path.abspath(argv[1] if len(argv) == 2 else default).rstrip("/")
    if os.path.basename(fsw_dir) != "fsw" or not os.path.isdir(fsw_dir):
        print(f"check_layering: {fsw_dir} is not an fsw/ folder", file=sys.stderr)
        return 2
    report, files = check(fsw_dir)
    for line in report:
        print(line)
    print(f"check_layering: {files} files under fsw/, {len(report)} violation(s)")
    return 1 if report else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
