"""Web sources against a local server on 127.0.0.1 that answers with the Openverse / Commons response shapes,
plus hostile input: private redirects, a 2 GB body, a 50,000 x 50,000 PNG, an SVG with entities, a timeout."""

from __future__ import annotations

import io
import json
import struct
import threading
import time
import zlib
from collections.abc import Iterator
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import parse_qs, urlsplit

import httpx
import numpy as np
import pytest
from PIL import Image

from app.scene import EmbeddedLibrary, FetchError, Scene, SceneGenerator
from app.scene.segment import GrabCutSegmenter, TitleDetector
from app.scene.web import OpenverseSource, SafeFetcher, WebSettings, WikimediaSource, web_sources
from tests.conftest import require_tool
from tests.scene.scene_inputs import make_scene_input


def _dog_photo() -> bytes:
    """A 'photo': the library dog in colour on a plain grey background, as a PNG."""
    lib = EmbeddedLibrary.default()
    cut = lib.cutout(lib.search("dog")[0].key, 160, 150)
    img = np.full((200, 220, 3), 170, np.uint8)
    a = cut.colour[:, :, 3:4] / 255.0
    img[25:175, 30:190] = (cut.colour[:, :, :3] * a + img[25:175, 30:190] * (1 - a)).astype(np.uint8)
    buf = io.BytesIO()
    Image.fromarray(img).save(buf, format="PNG")
    return buf.getvalue()


def _png_header(width: int, height: int) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
            + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))


XXE = b'<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY x SYSTEM "file:///etc/passwd">]><svg>&x;</svg>'
DOG = _dog_photo()


class Handler(BaseHTTPRequestHandler):
    hits: dict[str, int] = {}
    order = ["redirect-private", "big", "bomb", "xxe", "slow", "dog"]

    def log_message(self, *args: object) -> None:  # quiet
        pass

    def _send(self, body: bytes, ctype: str, status: int = 200, headers: dict[str, str] | None = None) -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        for k, v in (headers or {}).items():
            self.send_header(k, v)
        if "Content-Length" not in (headers or {}):
            self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    def do_GET(self) -> None:  # noqa: N802 - http.server API
        parts = urlsplit(self.path)
        path, q = parts.path, parse_qs(parts.query)
        Handler.hits[path] = Handler.hits.get(path, 0) + 1
        base = f"http://127.0.0.1:{self.server.server_address[1]}"
        if path == "/v1/images/":
            order = q.get("q", [""])[0] == "dog" and Handler.order or []
            results = [{"id": f"id-{n}", "title": f"dog {n}", "url": f"{base}/img/{n}", "creator": "someone",
                        "license": "by", "license_version": "2.0", "foreign_landing_url": f"{base}/page/{n}",
                        "filetype": "png", "tags": [{"name": "dog"}], "attribution": f'"dog {n}" by someone, CC BY 2.0'}
                       for n in order]
            self._send(json.dumps({"result_count": len(results), "page_count": 1, "page_size": 20, "page": 1,
                                   "results": results}).encode(), "application/json")
        elif path == "/w/api.php":
            pages = {"101": {"pageid": 101, "ns": 6, "title": "File:Dog on grass.png", "index": 1, "imageinfo": [
                {"url": f"{base}/img/dog", "thumburl": f"{base}/img/dog", "mime": "image/png",
                 "descriptionurl": f"{base}/wiki/File:Dog_on_grass.png",
                 "extmetadata": {"LicenseShortName": {"value": "CC BY-SA 4.0"}, "Artist": {"value": "A. Person"}}}]}}
            self._send(json.dumps({"batchcomplete": "", "query": {"pages": pages}}).encode(), "application/json")
        elif path == "/img/dog":
            self._send(DOG, "image/png")
        elif path == "/img/redirect-private":
            self._send(b"", "text/plain", 302, {"Location": "http://10.0.0.1/dog.png"})
        elif path == "/img/redirect-local":
            self._send(b"", "text/plain", 302, {"Location": "/img/dog"})
        elif path == "/img/big":
            self.send_response(200)
            self.send_header("Content-Type", "image/png")
            self.send_header("Content-Length", str(2_000_000_000))
            self.end_headers()
            self.wfile.write(b"\0" * 1024)
        elif path == "/img/chunked":
            self.send_response(200)
            self.send_header("Content-Type", "image/png")
            self.send_header("Transfer-Encoding", "chunked")
            self.end_headers()
            for _ in range(64):
                data = b"\0" * 4096
                self.wfile.write(f"{len(data):x}\r\n".encode() + data + b"\r\n")
            self.wfile.write(b"0\r\n\r\n")
        elif path == "/img/bomb":
            self._send(_png_header(50_000, 50_000), "image/png")
        elif path == "/img/xxe":
            self._send(XXE, "image/svg+xml")
        elif path == "/img/slow":
            time.sleep(1.0)
            self._send(DOG, "image/png")
        elif path == "/img/html":
            self._send(b"<html></html>", "text/html")
        elif path == "/img/flaky":
            if Handler.hits[path] == 1:
                self._send(b"busy", "text/plain", 503)
            else:
                self._send(DOG, "image/png")
        else:
            self._send(b"not found", "text/plain", 404)


class QuietServer(ThreadingHTTPServer):
    def handle_error(self, request: object, client_address: object) -> None:
        pass  # clients that give up (timeouts, size caps) close the connection mid-answer: expected here


@pytest.fixture(scope="module")
def server() -> Iterator[str]:
    httpd = QuietServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    t = threading.Thread(target=httpd.serve_forever, daemon=True)
    t.start()
    yield f"http://127.0.0.1:{httpd.server_address[1]}"
    httpd.shutdown()
    httpd.server_close()


def fetcher_for(base: str, tmp_path=None, **kw: object) -> SafeFetcher:
    settings = WebSettings(enabled=True, allow_loopback=True, timeout_s=0.4, retries=1, backoff_s=0.0,
                           max_bytes=200_000, cache_dir=tmp_path, openverse_url=f"{base}/v1/images/",
                           commons_url=f"{base}/w/api.php", **kw)  # type: ignore[arg-type]
    return SafeFetcher(settings, sleep=lambda s: None)


def test_ssrf_guard_refuses_non_public_addresses() -> None:
    f = SafeFetcher(WebSettings(), resolver=lambda host, port: {"evil.test": ["10.0.0.7"], "ok.test": ["93.184.216.34"],
                                                                "v6.test": ["::ffff:127.0.0.1"]}[host])
    for url, why in [("http://127.0.0.1/x.png", "loopback"), ("http://10.0.0.1/x.png", "private"),
                     ("http://169.254.169.254/latest/meta-data", "link-local"), ("http://192.168.1.1/", "private"),
                     ("http://[::1]/", "loopback"), ("http://evil.test/x.png", "private"),
                     ("http://v6.test/", "loopback"), ("http://0.0.0.0/", "unspecified")]:
        with pytest.raises(FetchError, match=why):
            f.check_url(url)
    for url in ("file:///etc/passwd", "ftp://ok.test/x", "gopher://ok.test/"):
        with pytest.raises(FetchError, match="only http"):
            f.check_url(url)
    f.check_url("https://ok.test/dog.png")  # a public address passes
    f.check_url("http://8.8.8.8/")


def test_redirect_to_loopback_is_refused_after_resolution() -> None:
    def handler(request: httpx.Request) -> httpx.Response:
        return httpx.Response(302, headers={"Location": "http://127.0.0.1:8080/admin"})

    f = SafeFetcher(WebSettings(retries=0), client=httpx.Client(transport=httpx.MockTransport(handler)),
                    resolver=lambda host, port: ["93.184.216.34"])
    with pytest.raises(FetchError, match="loopback"):
        f.get("http://images.example/dog.png", accept=("image/png",))


def test_requests_are_pinned_to_the_checked_address() -> None:
    """The address that passed the guard is the one connected to (no DNS rebinding between check and GET)."""
    seen: list[httpx.Request] = []

    def handler(request: httpx.Request) -> httpx.Response:
        seen.append(request)
        return httpx.Response(200, headers={"Content-Type": "image/png"}, content=DOG)

    f = SafeFetcher(WebSettings(retries=0), client=httpx.Client(transport=httpx.MockTransport(handler)),
                    resolver=lambda host, port: ["93.184.216.34"])
    assert f.get_image("https://images.example:8443/dog.png?x=1").data == DOG
    req = seen[0]
    assert req.url.host == "93.184.216.34" and req.url.port == 8443 and req.url.query == b"x=1"
    assert req.headers["host"] == "images.example:8443"
    assert req.extensions["sni_hostname"] == "images.example"


def test_hostile_responses_are_refused_with_a_reason(server: str) -> None:
    f = fetcher_for(server)
    cases = {"redirect-private": "10.0.0.1, a private", "big": "2000000000 bytes exceeds the cap",
             "chunked": "body exceeds the cap", "bomb": "decompression bomb", "xxe": "external content",
             "slow": "timed out", "html": "content type 'text/html'", "missing": "HTTP 404"}
    for name, why in cases.items():
        with pytest.raises(FetchError, match=why):
            f.get_image(f"{server}/img/{name}")
    assert f.get_image(f"{server}/img/redirect-local").data == DOG  # a redirect to an allowed host is followed
    assert f.get_image(f"{server}/img/flaky").data == DOG  # 503 then 200: retried with backoff


def test_disk_cache(server: str, tmp_path) -> None:
    f = fetcher_for(server, tmp_path)
    before = Handler.hits.get("/img/dog", 0)
    a = f.get_image(f"{server}/img/dog").data
    b = fetcher_for(server, tmp_path).get_image(f"{server}/img/dog").data
    assert a == b == DOG and Handler.hits["/img/dog"] == before + 1


def test_openverse_and_commons_shapes(server: str) -> None:
    f = fetcher_for(server)
    ov = OpenverseSource(f).search("dog", limit=10)
    assert [c.key.rsplit("/", 1)[1] for c in ov] == Handler.order
    c = ov[-1]
    assert c.provenance.source == "openverse" and c.provenance.licence == "CC BY 2.0"
    assert "someone" in c.provenance.attribution and c.provenance.url.endswith("/page/dog")
    assert OpenverseSource(f).fetch(c).data == DOG
    assert OpenverseSource(f).search("cat") == []
    wm = WikimediaSource(f).search("dog")
    assert len(wm) == 1 and wm[0].provenance.licence == "CC BY-SA 4.0" and wm[0].provenance.author == "A. Person"
    assert wm[0].claimed_label == "Dog on grass.png"
    assert web_sources(WebSettings(enabled=False)) == []
    assert [s.name for s in web_sources(f.settings, f)] == ["openverse", "wikimedia"]


def _dog_from_the_web(server: str, max_attempts: int) -> tuple[SceneGenerator, Scene]:
    """One dog generated from the test server's Openverse results first, the embedded library last."""
    lib = EmbeddedLibrary.default()
    layout, desc = make_scene_input([("dog_1", "dog", (0.3, 0.3, 0.3, 0.4), 0)])
    g = SceneGenerator([OpenverseSource(fetcher_for(server)), lib], library=lib, max_attempts=max_attempts)
    g._first_pick = lambda n, rng: 0  # type: ignore[method-assign]
    return g, g.generate(layout, desc, seed=0)


def test_generation_falls_back_past_hostile_results_to_the_library(server: str) -> None:
    g, scene = _dog_from_the_web(server, max_attempts=3)
    inst = scene.instance("dog_1")
    assert inst.asset.source == "openmoji" and inst.verified  # three refusals, S1 gives up, the library serves
    ev = [t.split("(")[0] for t in scene.trace]
    assert ev.count("negative") == 3 and g.stats.fetch_failures == 3


def test_generation_takes_the_next_good_web_image(server: str) -> None:
    _, scene = _dog_from_the_web(server, max_attempts=6)
    inst = scene.instance("dog_1")
    assert inst.asset.source == "openverse" and inst.asset.asset_id == "id-dog"
    assert not inst.verified  # title detection + GrabCut cut-out: unverified
    assert scene.masks["dog_1"].sum() > 1000 and (scene.raster < 128).any()


def test_grabcut_cuts_the_object_out() -> None:
    from app.scene.model import Provenance
    from app.scene.sources import Candidate, Fetched

    prov = Provenance("folder", "x", "x", "?", "?")
    cand = Candidate("dog", "x", 0, prov, "image/png", "dog")
    cut, verified = GrabCutSegmenter().segment("dog", cand, Fetched(DOG, "image/png"))
    rgba = np.asarray(Image.open(io.BytesIO(cut.data)))
    assert not verified and rgba.shape[2] == 4
    assert 0.2 < (rgba[:, :, 3] > 128).mean() < 0.95  # the grey background is cut away
    det = TitleDetector(EmbeddedLibrary.default().resolve).detect("dog", cand, Fetched(DOG, "image/png"))
    assert det.labels == ("dog",) and not det.verified


@pytest.mark.slow
def test_deeplab_plumbing_with_an_untrained_network() -> None:
    """The torch extra's code path, on an untrained DeepLabV3-MobileNetV3 (no weights are downloaded)."""
    require_tool("torchvision")
    import torch
    from torchvision.models.segmentation import DeepLabV3_MobileNet_V3_Large_Weights, deeplabv3_mobilenet_v3_large

    from app.scene.model import Provenance
    from app.scene.segment import VOC_CLASSES, WEIGHTS_FILE, DeepLabSegmenter
    from app.scene.sources import Candidate, Fetched

    w = DeepLabV3_MobileNet_V3_Large_Weights.DEFAULT
    assert w.url.endswith(WEIGHTS_FILE)
    ours = {"aeroplane": "airplane", "diningtable": "table", "motorbike": "motorcycle", "pottedplant": "potted plant",
            "tvmonitor": "tv"}
    assert tuple(ours.get(c, c) for c in w.meta["categories"][1:]) == VOC_CLASSES[1:]
    torch.manual_seed(0)
    model = deeplabv3_mobilenet_v3_large(weights=None, weights_backbone=None, num_classes=21).eval()
    seg = DeepLabSegmenter(model=model, transforms=w.transforms(), max_side=96)
    cand = Candidate("dog", "x", 0, Provenance("folder", "x", "x", "?", "?"), "image/png", "dog")
    lab = seg.label_map(np.asarray(Image.open(io.BytesIO(DOG)).convert("RGBA")))
    assert lab.shape == (200, 220) and lab.max() < 21
    det = seg.detect("dog", cand, Fetched(DOG, "image/png"))
    assert det.verified and all(d in VOC_CLASSES or d == "dog" for d in det.labels)
    with pytest.raises(FetchError, match="not a PASCAL VOC class"):
        seg.segment("kite", cand, Fetched(DOG, "image/png"))
