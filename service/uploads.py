"""Safe unpacking of uploaded corpus archives (zip, tar, tar.gz/bz2/xz).

Rejected with a clear error, before anything is written outside a fresh staging folder:
an unknown file type (by content, not by name), absolute or ``..`` member paths, links and
device files, too many members (counted from the headers before any file is written), more
unpacked bytes than ``max_unpacked_bytes`` and a compression ratio above
``max_compression_ratio`` (a zip or tar.gz bomb): both judged on the sizes the headers
declare, added up header by header before the data after each is inflated (a 1 MB tar.gz of
1 GiB stops at its first header), and again on the bytes written (a lying header does not
help). The size of the upload itself is limited by
``BodyLimitMiddleware`` while the body is received.
"""

from __future__ import annotations

import bz2
import gzip
import lzma
import shutil
import stat
import tarfile
import zipfile
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import IO, Callable, Iterator

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from service.errors import InvalidInput, LimitExceeded, UnsupportedMedia, error_body

ARCHIVE_TYPES = "zip, tar, tar.gz, tar.bz2, tar.xz"
CHUNK = 1 << 20


@dataclass(frozen=True)
class ArchiveLimits:
    max_unpacked_bytes: int
    max_members: int
    max_ratio: float


def sniff(head: bytes) -> str:
    """The archive type from its first bytes (at least 262), else UnsupportedMedia."""
    if head.startswith(b"PK\x03\x04") or head.startswith(b"PK\x05\x06"):
        return "zip"
    if head.startswith(b"\x1f\x8b"):
        return "tar.gz"
    if head.startswith(b"BZh"):
        return "tar.bz2"
    if head.startswith(b"\xfd7zXZ\x00"):
        return "tar.xz"
    if len(head) >= 262 and head[257:262] == b"ustar":
        return "tar"
    raise UnsupportedMedia(f"`file` is not an accepted archive; accepted: {ARCHIVE_TYPES}")


def _safe_name(name: str) -> PurePosixPath:
    if not name or "\x00" in name or "\\" in name:
        raise InvalidInput(f"`file`: archive member {name!r} has an invalid name")
    p = PurePosixPath(name)
    if p.is_absolute() or ".." in p.parts or (p.parts and p.parts[0].endswith(":")):
        raise InvalidInput(f"`file`: archive member {name!r} points outside the archive "
                           "(absolute path or '..'): rejected")
    return p


class _Budget:
    def __init__(self, limits: ArchiveLimits, packed: int) -> None:
        self.limits, self.packed = limits, max(packed, 1)
        self.written = 0
        self.members = 0
        self.current = ""  # the member being unpacked (its name in the archive)

    def member(self, name: str = "") -> None:
        self.members += 1
        self.current = name

    def count(self, n: int) -> None:
        """All members at once, before anything is written."""
        if n > self.limits.max_members:
            raise LimitExceeded("max_archive_members", f"`file` has more than "
                                f"{self.limits.max_members} members (limit "
                                "`max_archive_members`); nothing was unpacked", 413)
        if self.members > self.limits.max_members:
            raise LimitExceeded("max_archive_members", f"`file` has more than "
                                f"{self.limits.max_members} members (limit "
                                "`max_archive_members`)", 413)

    def declared(self, total: int) -> None:
        self._check(total)

    def add(self, n: int) -> None:
        self.written += n
        self._check(self.written)

    def _check(self, total: int) -> None:
        if total > self.limits.max_unpacked_bytes:
            raise LimitExceeded("max_unpacked_bytes", f"`file` unpacks to more than "
                                f"{self.limits.max_unpacked_bytes} bytes (limit "
                                "`max_unpacked_bytes`): rejected", 413)
        if total > 1_000_000 and total / self.packed > self.limits.max_ratio:
            raise LimitExceeded("max_compression_ratio", f"`file` unpacks to {total} bytes "
                                f"from {self.packed} (ratio above {self.limits.max_ratio:g}, "
                                "limit `max_compression_ratio`): rejected as a zip bomb", 413)


def _copy(src: IO[bytes], dest: Path, budget: _Budget, declared: int | None) -> None:
    dest.parent.mkdir(parents=True, exist_ok=True)
    n = 0
    with open(dest, "xb") as out:
        while chunk := src.read(CHUNK):
            n += len(chunk)
            budget.add(len(chunk))
            if declared is not None and n > declared:
                raise InvalidInput(f"`file`: member {dest.name!r} is larger than its header says")
            out.write(chunk)


def _zip_members(zf: zipfile.ZipFile) -> Iterator[zipfile.ZipInfo]:
    for info in zf.infolist():
        ftype = stat.S_IFMT(info.external_attr >> 16)  # 0: no Unix mode stored
        if ftype and ftype not in (stat.S_IFREG, stat.S_IFDIR):
            raise InvalidInput(f"`file`: archive member {info.filename!r} is a link or a "
                               "device file: rejected")
        yield info


def extract(archive: Path, dest: Path, limits: ArchiveLimits) -> int:
    """Unpack ``archive`` into the new folder ``dest``; returns the number of files.

    On any error ``dest`` is removed and the error raised (InvalidInput, LimitExceeded,
    UnsupportedMedia).
    """
    with open(archive, "rb") as f:
        kind = sniff(f.read(512))
    dest.mkdir(parents=True, exist_ok=False)
    budget = _Budget(limits, archive.stat().st_size)
    try:
        n = (_extract_zip(archive, dest, budget) if kind == "zip" else
             _extract_tar(archive, dest, budget, kind))
    except (zipfile.BadZipFile, tarfile.TarError, EOFError, OSError) as e:
        shutil.rmtree(dest, ignore_errors=True)
        if isinstance(e, FileExistsError):
            raise InvalidInput("`file`: an archive member appears twice") from None
        if isinstance(e, OSError) and e.strerror:  # its str() names the server's path
            raise InvalidInput(f"`file`: archive member {budget.current[:200]!r} cannot be "
                               f"unpacked: {e.strerror}") from None
        raise InvalidInput(f"`file` is a damaged or truncated {kind} archive: {e}") from None
    except BaseException:
        shutil.rmtree(dest, ignore_errors=True)
        raise
    if n == 0:
        shutil.rmtree(dest, ignore_errors=True)
        raise InvalidInput("`file`: the archive holds no files")
    return n


def _target(dest: Path, name: str) -> Path:
    p = (dest / _safe_name(name)).resolve()
    if not p.is_relative_to(dest.resolve()):
        raise InvalidInput(f"`file`: archive member {name!r} points outside the archive")
    return p


def _extract_zip(archive: Path, dest: Path, budget: _Budget) -> int:
    n = 0
    with zipfile.ZipFile(archive) as zf:
        budget.count(len(zf.infolist()))  # the central directory: counted before writing
        members = list(_zip_members(zf))
        budget.declared(sum(i.file_size for i in members))
        for info in members:
            budget.member(info.filename)
            target = _target(dest, info.filename)
            if info.is_dir():
                target.mkdir(parents=True, exist_ok=True)
                continue
            with zf.open(info) as src:
                _copy(src, target, budget, info.file_size)
            n += 1
    return n


_OPENERS = {"tar": open, "tar.gz": gzip.open, "tar.bz2": bz2.open, "tar.xz": lzma.open}
_EXTENDED = frozenset(b"xgLK")  # pax and GNU long-name headers: part of the next member


def count_tar_members(archive: Path, kind: str, stop_after: int,
                      declared: Callable[[int], None] | None = None) -> int:
    """Members of a tar archive, counted from its 512-byte headers alone (about 10x faster
    than ``tarfile``, which builds a TarInfo per member); stops once past ``stop_after``.

    ``declared(total)`` is told the bytes the members so far say they hold, at each header,
    before the data after it is read (for a compressed tar: inflated): it raises to stop a
    bomb at its limit, not after inflating all of it."""
    n = total = 0
    with _OPENERS[kind](archive, "rb") as f:
        while n <= stop_after:
            head = f.read(512)
            if len(head) < 512 or head.count(0) == 512:
                break
            raw = head[124:136]
            try:
                size = (int.from_bytes(raw[1:], "big") if raw[0] & 0x80 else
                        int(raw.replace(b"\0", b" ").strip() or b"0", 8))
            except ValueError:
                raise tarfile.ReadError(f"bad size field in the header of member {n + 1}") from None
            if head[156] not in _EXTENDED:
                n += 1
                total += size
                if declared is not None:
                    declared(total)
            f.seek((size + 511) // 512 * 512, 1)
    return n


def _extract_tar(archive: Path, dest: Path, budget: _Budget, kind: str = "tar") -> int:
    n = 0
    declared = 0
    budget.count(count_tar_members(archive, kind, budget.limits.max_members, budget.declared))
    with tarfile.open(archive, mode="r:*") as tf:
        members = []
        for member in tf:  # first every header (no data is written): count, types, sizes
            budget.count(len(members) + 1)
            if not (member.isfile() or member.isdir()):
                raise InvalidInput(f"`file`: archive member {member.name!r} is a link or a "
                                   "device file: rejected")
            _safe_name(member.name)
            declared += member.size if member.isfile() else 0
            budget.declared(declared)
            members.append(member)
        for member in members:
            budget.member(member.name)
            target = _target(dest, member.name)
            if member.isdir():
                target.mkdir(parents=True, exist_ok=True)
                continue
            src = tf.extractfile(member)
            assert src is not None
            _copy(src, target, budget, member.size)
            n += 1
    return n


class BodyLimitMiddleware:
    """Answers 413 naming the limit as soon as a request body is too big (by its
    Content-Length, or while it streams in), before the app parses or stores anything.

    ``limits``: POST path -> (setting name, bytes), e.g. ``/v1/models`` ->
    ``("max_upload_bytes", ...)``; ``multipart``: POST path -> the limit of its multipart
    requests, where they differ (a voice line's file part on ``/v1/synthesize``).
    """

    def __init__(self, app: ASGIApp, limits: dict[str, tuple[str, int]],
                 multipart: dict[str, tuple[str, int]] | None = None) -> None:
        self.app, self.limits, self.multipart = app, limits, multipart or {}

    def _limit(self, scope: Scope) -> tuple[str, int] | None:
        if scope["type"] != "http" or scope["method"] != "POST":
            return None
        path = scope["path"].rstrip("/")
        if path in self.multipart and any(
                k == b"content-type" and v.lower().startswith(b"multipart/form-data")
                for k, v in scope.get("headers", [])):
            return self.multipart[path]
        return self.limits.get(path)

    @staticmethod
    async def _reject(send: Send, name: str, max_bytes: int) -> None:
        import json

        what = "the request body" if name == "max_request_bytes" else "the upload"
        exc = LimitExceeded(name, f"{what} is larger than {max_bytes} bytes (limit `{name}`)", 413)
        body = json.dumps(error_body(exc, limit=name)).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"),
                                (b"content-length", str(len(body)).encode()),
                                (b"connection", b"close")]})
        await send({"type": "http.response.body", "body": body})

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        limit = self._limit(scope)
        if limit is None:
            await self.app(scope, receive, send)
            return
        name, max_bytes = limit
        for k, v in scope.get("headers", []):
            if k == b"content-length" and v.isdigit() and int(v) > max_bytes:
                await self._reject(send, name, max_bytes)
                return
        seen = 0
        exceeded = False
        started = False

        async def limited_receive() -> Message:
            nonlocal seen, exceeded
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > max_bytes:
                    exceeded = True
                    return {"type": "http.disconnect"}
            return message

        async def guarded_send(message: Message) -> None:
            nonlocal started
            if exceeded:
                return  # the app's reply to a cut-off body is replaced by the 413 below
            started = started or message["type"] == "http.response.start"
            await send(message)

        try:
            await self.app(scope, limited_receive, guarded_send)
        except Exception:
            if not exceeded:
                raise
        if exceeded and not started:
            await self._reject(send, name, max_bytes)
