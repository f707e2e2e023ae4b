"""Web image sources (off by default): the Openverse API and the Wikimedia Commons API, over httpx.

Everything fetched from the web goes through :class:`SafeFetcher`:

- SSRF guard: only http(s); every host (the first URL and every redirect hop) is resolved and refused when
  any address is private, loopback, link-local, multicast, reserved or unspecified (``allow_loopback``
  admits 127.0.0.0/8 and ::1 for tests against a local server). Redirects are followed by hand, at most
  ``max_redirects``.
- Size cap: a Content-Length over ``max_bytes`` is refused before reading; a body is read in chunks and
  refused as soon as it passes the cap.
- Content-type check (images: png / jpeg / webp / gif / svg; API answers: json); SVG is screened for
  entities and external references, raster images for decompression bombs (pixel cap, from the header).
- Timeouts, retries with exponential backoff on transport errors, 429 and 5xx.
- Responses and images cached on disk (``cache_dir``), keyed by URL.

A refused or failed fetch raises :class:`~app.scene.sources.FetchError` with the reason; the generator takes
it as a negative verdict and changes the image (S1), falling back to the next source (the library).

:class:`WebSettings` is this stage's options record; the pipeline fills it from ``app.settings.Settings``
(``SKETCHBOT_WEB_SEARCH=1`` turns web search on; ``SKETCHBOT_WEB_ALLOW_LOOPBACK``, ``SKETCHBOT_OPENVERSE_URL``,
``SKETCHBOT_COMMONS_URL``, ``SKETCHBOT_WEB_TIMEOUT``, ``SKETCHBOT_WEB_MAX_BYTES``; the cache under the data
directory's ``cache/web``). Nothing here reads the environment.
"""

from __future__ import annotations

import hashlib
import io
import ipaddress
import json
import socket
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import httpx
from PIL import Image

from app.scene.model import Provenance
from app.scene.render import MAX_IMAGE_PIXELS, check_svg
from app.scene.sources import Candidate, Fetched, FetchError

IMAGE_TYPES = ("image/png", "image/jpeg", "image/webp", "image/gif", "image/svg+xml")
JSON_TYPES = ("application/json",)

Resolver = Callable[[str, int], list[str]]


def system_resolver(host: str, port: int) -> list[str]:
    """All addresses a host name resolves to (getaddrinfo)."""
    try:
        infos = socket.getaddrinfo(host, port, proto=socket.IPPROTO_TCP)
    except socket.gaierror as exc:
        raise FetchError(f"cannot resolve host {host!r}: {exc}") from exc
    return sorted({str(i[4][0]) for i in infos})


@dataclass(frozen=True)
class WebSettings:
    enabled: bool = False
    allow_loopback: bool = False
    timeout_s: float = 10.0
    retries: int = 2
    backoff_s: float = 0.5
    max_bytes: int = 10_000_000
    max_json_bytes: int = 2_000_000
    max_redirects: int = 3
    cache_dir: Path | None = None
    user_agent: str = "sketchbot/0.1 (text-to-drawing research robot; offline-first)"
    openverse_url: str = "https://api.openverse.org/v1/images/"
    commons_url: str = "https://commons.wikimedia.org/w/api.php"


def _blocked(addr: str, allow_loopback: bool) -> str | None:
    """Why an address may not be fetched from, or None."""
    ip = ipaddress.ip_address(addr.split("%")[0])
    if isinstance(ip, ipaddress.IPv6Address) and ip.ipv4_mapped is not None:
        ip = ip.ipv4_mapped
    if ip.is_loopback:
        return None if allow_loopback else "loopback"
    for what, bad in (("unspecified", ip.is_unspecified), ("link-local", ip.is_link_local),
                      ("multicast", ip.is_multicast), ("private", ip.is_private), ("reserved", ip.is_reserved)):
        if bad:
            return what
    return None


class SafeFetcher:
    """GET with the SSRF guard, caps, retries and a disk cache (see the module docstring)."""

    def __init__(self, settings: WebSettings | None = None, *, client: httpx.Client | None = None,
                 resolver: Resolver = system_resolver, sleep: Callable[[float], None] = time.sleep) -> None:
        self.settings = settings or WebSettings()
        self.client = client or httpx.Client(timeout=self.settings.timeout_s, follow_redirects=False,
                                             headers={"User-Agent": self.settings.user_agent})
        self.resolver = resolver
        self.sleep = sleep

    def check_url(self, url: str) -> str:
        """Refuse URLs that are not http(s) or whose host resolves to a non-public address; returns the
        address the request is then pinned to (so a second DNS answer cannot rebind it)."""
        parts = urlsplit(url)
        if parts.scheme not in ("http", "https"):
            raise FetchError(f"refused {url!r}: only http and https URLs are fetched")
        host = parts.hostname
        if not host:
            raise FetchError(f"refused {url!r}: no host")
        port = parts.port or (443 if parts.scheme == "https" else 80)
        try:
            addrs = [str(ipaddress.ip_address(host))]
        except ValueError:
            addrs = self.resolver(host, port)
        if not addrs:
            raise FetchError(f"refused {url!r}: {host} resolves to no address")
        for a in addrs:
            why = _blocked(a, self.settings.allow_loopback)
            if why:
                raise FetchError(f"refused {url!r}: {host} resolves to {a}, a {why} address")
        return addrs[0]

    def _pinned(self, url: str, addr: str) -> httpx.Request:
        """A GET of url sent to the checked address: Host header and TLS server name stay the original host."""
        u = httpx.URL(url)
        ip_host = f"[{addr}]" if ":" in addr else addr
        headers = {"Host": u.netloc.decode("ascii")}
        extensions = {"sni_hostname": u.host} if u.scheme == "https" else {}
        return self.client.build_request("GET", u.copy_with(host=ip_host.strip("[]")), headers=headers,
                                         extensions=extensions)

    # ------------------------------------------------------------------ cache
    def _cache_paths(self, url: str) -> tuple[Path, Path] | None:
        if self.settings.cache_dir is None:
            return None
        h = hashlib.sha256(url.encode()).hexdigest()
        d = self.settings.cache_dir / h[:2]
        return d / f"{h}.bin", d / f"{h}.json"

    def _cached(self, url: str) -> tuple[bytes, str] | None:
        paths = self._cache_paths(url)
        if paths and paths[0].is_file() and paths[1].is_file():
            meta = json.loads(paths[1].read_text(encoding="utf-8"))
            return paths[0].read_bytes(), meta["content_type"]
        return None

    def _store(self, url: str, data: bytes, content_type: str) -> None:
        paths = self._cache_paths(url)
        if paths is None:
            return
        paths[0].parent.mkdir(parents=True, exist_ok=True)
        tmp = paths[0].with_suffix(".tmp")
        tmp.write_bytes(data)
        tmp.replace(paths[0])
        paths[1].write_text(json.dumps({"url": url, "content_type": content_type}), encoding="utf-8")

    # ------------------------------------------------------------------ GET
    def get(self, url: str, *, accept: Sequence[str], max_bytes: int | None = None,
            params: dict[str, str] | None = None) -> tuple[bytes, str]:
        """Body and content type of a GET, after the guard; FetchError with the reason otherwise."""
        full = str(httpx.URL(url, params=params)) if params else url
        hit = self._cached(full)
        if hit is not None:
            return hit
        cap = max_bytes or self.settings.max_bytes
        last: Exception | None = None
        for attempt in range(self.settings.retries + 1):
            if attempt:
                self.sleep(self.settings.backoff_s * 2 ** (attempt - 1))
            try:
                data, ctype = self._get_once(full, accept, cap)
            except _Retry as exc:
                last = exc
                continue
            self._store(full, data, ctype)
            return data, ctype
        raise FetchError(f"giving up on {full!r} after {self.settings.retries + 1} tries: {last}")

    def _get_once(self, url: str, accept: Sequence[str], cap: int) -> tuple[bytes, str]:
        current = url
        for _ in range(self.settings.max_redirects + 1):
            addr = self.check_url(current)
            try:
                resp = self.client.send(self._pinned(current, addr), stream=True)
                try:
                    if resp.status_code in (301, 302, 303, 307, 308):
                        loc = resp.headers.get("location")
                        if not loc:
                            raise FetchError(f"redirect without a location from {current!r}")
                        current = urljoin(current, loc)
                        continue
                    return self._body(resp, current, accept, cap)
                finally:
                    resp.close()
            except httpx.TimeoutException as exc:
                raise _Retry(f"timed out fetching {current!r}") from exc
            except httpx.TransportError as exc:
                raise _Retry(f"transport error fetching {current!r}: {exc}") from exc
        raise FetchError(f"refused {url!r}: more than {self.settings.max_redirects} redirects")

    @staticmethod
    def _body(resp: httpx.Response, url: str, accept: Sequence[str], cap: int) -> tuple[bytes, str]:
        if resp.status_code == 429 or resp.status_code >= 500:
            raise _Retry(f"HTTP {resp.status_code} from {url!r}")
        if resp.status_code != 200:
            raise FetchError(f"HTTP {resp.status_code} from {url!r}")
        ctype = resp.headers.get("content-type", "").split(";")[0].strip().lower()
        if not any(ctype == a for a in accept):
            raise FetchError(f"refused {url!r}: content type {ctype or 'none'!r}, expected {', '.join(accept)}")
        length = resp.headers.get("content-length")
        if length is not None and length.isdigit() and int(length) > cap:
            raise FetchError(f"refused {url!r}: {int(length)} bytes exceeds the cap of {cap}")
        buf = bytearray()
        for chunk in resp.iter_bytes():
            buf += chunk
            if len(buf) > cap:
                raise FetchError(f"refused {url!r}: body exceeds the cap of {cap} bytes")
        return bytes(buf), ctype

    def get_json(self, url: str, params: dict[str, str]) -> dict:
        data, _ = self.get(url, accept=JSON_TYPES, max_bytes=self.settings.max_json_bytes, params=params)
        try:
            out = json.loads(data)
        except ValueError as exc:
            raise FetchError(f"invalid JSON from {url!r}: {exc}") from exc
        if not isinstance(out, dict):
            raise FetchError(f"unexpected JSON from {url!r}: not an object")
        return out

    def get_image(self, url: str) -> Fetched:
        data, ctype = self.get(url, accept=IMAGE_TYPES)
        check_image_bytes(data, ctype)
        return Fetched(data=data, media_type=ctype)


class _Retry(FetchError):
    """A failure worth retrying (timeout, transport error, 429, 5xx)."""


def check_image_bytes(data: bytes, media_type: str) -> None:
    """Screen fetched image bytes: SVG for external content, rasters for their pixel count (header only)."""
    if media_type == "image/svg+xml":
        check_svg(data)
        return
    try:
        with Image.open(io.BytesIO(data)) as im:
            w, h = im.size
    except Image.DecompressionBombError as exc:
        raise FetchError(f"image refused as a decompression bomb: {exc}") from exc
    except Exception as exc:  # not an image at all
        raise FetchError(f"not a readable image ({media_type}): {exc}") from exc
    if w * h > MAX_IMAGE_PIXELS:
        raise FetchError(f"image of {w} x {h} px refused as a decompression bomb (cap {MAX_IMAGE_PIXELS} px)")


def _query(label: str, properties: Sequence[str]) -> str:
    return " ".join([*properties, label]).strip()


class OpenverseSource:
    """Openverse image search (``GET /v1/images/?q=...``), openly licensed images with attribution."""

    name = "openverse"

    def __init__(self, fetcher: SafeFetcher) -> None:
        self.fetcher = fetcher

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        try:
            page = self.fetcher.get_json(self.fetcher.settings.openverse_url,
                                         {"q": _query(label, properties), "page_size": str(limit), "mature": "false"})
        except FetchError:
            return []
        out = []
        for rank, r in enumerate(page.get("results", [])[:limit]):
            url = r.get("thumbnail") or r.get("url")  # Openverse's thumbnail proxy: small, same size for all
            if not isinstance(url, str):
                continue
            lic = f"CC {str(r.get('license', '')).upper()} {r.get('license_version', '')}".strip()
            title = str(r.get("title") or "")
            tags = " ".join(str(t.get("name", "")) for t in r.get("tags") or [] if isinstance(t, dict))
            prov = Provenance(source="openverse", asset_id=str(r.get("id", url)), title=title, licence=lic,
                              attribution=str(r.get("attribution") or f'"{title}" by {r.get("creator")}, {lic}'),
                              url=str(r.get("foreign_landing_url") or url), author=r.get("creator"))
            out.append(Candidate(label=label, key=url, rank=rank, provenance=prov,
                                 media_type=f"image/{r.get('filetype') or 'jpeg'}", claimed_label=f"{title} {tags}"))
        return out

    def fetch(self, candidate: Candidate) -> Fetched:
        return self.fetcher.get_image(candidate.key)


class WikimediaSource:
    """Wikimedia Commons search (``action=query&generator=search`` over the File namespace, with imageinfo)."""

    name = "wikimedia"

    def __init__(self, fetcher: SafeFetcher, thumb_width: int = 640) -> None:
        self.fetcher = fetcher
        self.thumb_width = thumb_width

    def search(self, label: str, limit: int = 8, properties: Sequence[str] = ()) -> list[Candidate]:
        params = {"action": "query", "format": "json", "generator": "search", "gsrnamespace": "6",
                  "gsrsearch": f"{_query(label, properties)} filetype:bitmap", "gsrlimit": str(limit),
                  "prop": "imageinfo", "iiprop": "url|mime|size|extmetadata", "iiurlwidth": str(self.thumb_width)}
        try:
            data = self.fetcher.get_json(self.fetcher.settings.commons_url, params)
        except FetchError:
            return []
        pages = list((data.get("query") or {}).get("pages", {}).values())
        pages.sort(key=lambda p: p.get("index", 0))
        out = []
        for rank, p in enumerate(pages[:limit]):
            info = (p.get("imageinfo") or [{}])[0]
            url = info.get("thumburl") or info.get("url")
            if not isinstance(url, str):
                continue
            meta = info.get("extmetadata") or {}

            def mv(key: str, meta: dict = meta) -> str:
                v = meta.get(key) or {}
                return str(v.get("value", "")) if isinstance(v, dict) else ""

            title = str(p.get("title", "")).removeprefix("File:")
            lic = mv("LicenseShortName") or "see source"
            author = mv("Artist") or None
            prov = Provenance(source="wikimedia", asset_id=str(p.get("pageid", url)), title=title, licence=lic,
                              attribution=mv("Attribution") or f"{title} by {author or 'unknown'}, {lic}, "
                                                               "via Wikimedia Commons",
                              url=str(info.get("descriptionurl") or url), author=author)
            out.append(Candidate(label=label, key=url, rank=rank, provenance=prov,
                                 media_type=str(info.get("mime") or "image/jpeg"), claimed_label=title))
        return out

    def fetch(self, candidate: Candidate) -> Fetched:
        return self.fetcher.get_image(candidate.key)


def web_sources(settings: WebSettings, fetcher: SafeFetcher | None = None) -> list:
    """The web sources when web search is on (settings), else []."""
    if not settings.enabled:
        return []
    fetcher = fetcher or SafeFetcher(settings)
    return [OpenverseSource(fetcher), WikimediaSource(fetcher)]


__all__ = ["OpenverseSource", "SafeFetcher", "WebSettings", "WikimediaSource", "check_image_bytes", "web_sources"]
