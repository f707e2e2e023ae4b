"""Detection and segmentation of retrieved photos (section 4.5.1: a 20-class PASCAL VOC pixel labeller).

- :class:`DeepLabSegmenter`: torchvision's DeepLabV3-MobileNetV3-Large semantic segmentation, whose 21
  outputs are background + the 20 PASCAL VOC categories, like the dissertation's detector. Detection =
  the VOC classes covering enough pixels; segmentation = the wanted class's mask. torch / torchvision are
  an optional extra, imported lazily; weights come through torchvision's weights API (downloaded once when
  online into TORCH_HOME; ``fetch_weights`` is what ``sketchbot models fetch`` calls) and are never
  downloaded implicitly: without cached weights :meth:`DeepLabSegmenter.available` is False.
- :class:`GrabCutSegmenter`: OpenCV GrabCut from a centred rectangle, for labels outside VOC or when the
  weights are absent. Its cut-outs are marked unverified.
- :class:`TitleDetector`: detection by the label the source claims (its title / tags): unverified.
- :class:`PhotoSegmenter`: the segmenter the generator uses: curated pictures keep their own alpha, photos
  go to DeepLab when it is available and knows the label, else GrabCut.
"""

from __future__ import annotations

import io
import os
import re
import threading
from collections.abc import Callable
from pathlib import Path

import cv2
import numpy as np
from PIL import Image

from app.scene.render import decode_raster
from app.scene.sources import Candidate, Fetched, FetchError
from app.scene.verified import Detection

#: The 20 PASCAL VOC categories in torchvision's output order (index 0 is background), with our labels.
VOC_CLASSES: tuple[str, ...] = (
    "background", "airplane", "bicycle", "bird", "boat", "bottle", "bus", "car", "cat", "chair", "cow",
    "table", "dog", "horse", "motorcycle", "person", "potted plant", "sheep", "sofa", "train", "tv",
)
#: Library labels a VOC class also stands for (the detector sees "person" for a man, a woman, a child...).
VOC_ALIASES: dict[str, str] = {"man": "person", "woman": "person", "boy": "person", "girl": "person",
                               "child": "person", "taxi": "car", "police car": "car", "ship": "boat",
                               "computer": "tv"}
#: Smallest fraction of the picture a class must cover to count as detected.
MIN_CLASS_AREA = 0.02


def voc_class(label: str) -> str | None:
    lab = VOC_ALIASES.get(label, label)
    return lab if lab in VOC_CLASSES[1:] else None


def _png(rgba: np.ndarray) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(rgba).save(buf, format="PNG")
    return buf.getvalue()


def _photo(fetched: Fetched, max_side: int = 512) -> np.ndarray:
    """Decoded RGBA photo, downscaled so its longer side is at most max_side (segmentation resolution)."""
    if fetched.media_type == "image/svg+xml":
        raise FetchError("an SVG is not a photo to segment")
    img = decode_raster(fetched.data)
    s = max_side / max(img.shape[:2])
    if s < 1.0:
        img = cv2.resize(img, (max(1, round(img.shape[1] * s)), max(1, round(img.shape[0] * s))),
                         interpolation=cv2.INTER_AREA)
    return img


def cutout_from_mask(rgba: np.ndarray, mask: np.ndarray) -> Fetched:
    """The picture cropped to the mask's bounding box, alpha = mask (feathered by one pixel)."""
    if not mask.any():
        raise FetchError("segmentation found no object pixels")
    ys, xs = np.nonzero(mask)
    y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
    out = rgba[y0:y1, x0:x1].copy()
    alpha = cv2.GaussianBlur(mask[y0:y1, x0:x1].astype(np.uint8) * 255, (3, 3), 0)
    out[:, :, 3] = np.minimum(out[:, :, 3], alpha)
    return Fetched(data=_png(out), media_type="image/png")


class GrabCutSegmenter:
    """GrabCut (OpenCV) from a rectangle with a 5 % margin; the largest connected foreground component."""

    def __init__(self, iterations: int = 4, margin: float = 0.05) -> None:
        self.iterations, self.margin = iterations, margin

    def mask(self, rgba: np.ndarray) -> np.ndarray:
        h, w = rgba.shape[:2]
        bgr = cv2.cvtColor(rgba[:, :, :3], cv2.COLOR_RGB2BGR)
        m = np.zeros((h, w), np.uint8)
        mx, my = max(1, int(w * self.margin)), max(1, int(h * self.margin))
        rect = (mx, my, max(1, w - 2 * mx), max(1, h - 2 * my))
        bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
        cv2.grabCut(bgr, m, rect, bgd, fgd, self.iterations, cv2.GC_INIT_WITH_RECT)
        fg = ((m == cv2.GC_FGD) | (m == cv2.GC_PR_FGD)).astype(np.uint8)
        n, lab, stats, _ = cv2.connectedComponentsWithStats(fg, connectivity=8)
        if n <= 1:
            return fg.astype(bool)
        biggest = 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))
        return lab == biggest

    def segment(self, label: str, candidate: Candidate, fetched: Fetched) -> tuple[Fetched, bool]:
        rgba = _photo(fetched)
        return cutout_from_mask(rgba, self.mask(rgba)), False


class TitleDetector:
    """Detection by what the source claims the picture shows (title, tags): a weak, unverified verdict."""

    def __init__(self, resolve: Callable[[str], str | None]) -> None:
        self.resolve = resolve

    def detect(self, label: str, candidate: Candidate, fetched: Fetched) -> Detection:
        words = re.findall(r"[a-z]+", candidate.claimed_label.lower())
        found = []
        for n in (2, 1):  # two-word names first ("teddy bear"), then single words
            for i in range(len(words) - n + 1):
                hit = self.resolve(" ".join(words[i: i + n]))
                if hit and hit not in found:
                    found.append(hit)
        return Detection(labels=tuple(found), verified=False)


#: File name of torchvision's DeepLabV3-MobileNetV3-Large COCO-VOC weights in the hub cache.
WEIGHTS_FILE = "deeplabv3_mobilenet_v3_large-fc3c493d.pth"


def _torch_hub_dir() -> Path:
    """torch.hub.get_dir() without importing torch (TORCH_HOME, else XDG_CACHE_HOME/torch, else ~/.cache/torch)."""
    home = os.environ.get("TORCH_HOME") or os.path.join(os.environ.get("XDG_CACHE_HOME", "~/.cache"), "torch")
    return Path(os.path.expanduser(home)) / "hub"


class DeepLabSegmenter:
    """torchvision DeepLabV3-MobileNetV3-Large (COCO-VOC labels): detection and segmentation of VOC classes.

    ``model`` / ``transforms`` may be injected (tests use an untrained network; nothing is downloaded).
    """

    def __init__(self, device: str = "cpu", max_side: int = 520, *, model: object | None = None,
                 transforms: Callable | None = None) -> None:
        self.device, self.max_side = device, max_side
        self._model = model
        self._transforms = transforms
        self._load_lock = threading.Lock()  # generations share a segmenter: the network is loaded once

    @staticmethod
    def _weights():
        from torchvision.models.segmentation import DeepLabV3_MobileNet_V3_Large_Weights

        return DeepLabV3_MobileNet_V3_Large_Weights.DEFAULT

    @classmethod
    def weights_path(cls) -> Path:
        """Where torchvision caches the weights file."""
        return _torch_hub_dir() / "checkpoints" / WEIGHTS_FILE

    @classmethod
    def available(cls) -> bool:
        """torchvision installed and the weights already cached (never downloads, never imports torch)."""
        import importlib.util

        return importlib.util.find_spec("torchvision") is not None and cls.weights_path().is_file()

    @classmethod
    def fetch_weights(cls) -> Path:
        """Download the weights once into TORCH_HOME (``sketchbot models fetch``)."""
        try:
            from torchvision.models.segmentation import deeplabv3_mobilenet_v3_large
        except ImportError as exc:
            raise RuntimeError("the torch extra is not installed: pip install 'sketchbot[torch]'") from exc
        deeplabv3_mobilenet_v3_large(weights=cls._weights())
        return cls.weights_path()

    def _load(self):
        with self._load_lock:
            if self._model is None:
                if not self.available():
                    raise FetchError("DeepLabV3 weights are not cached; run 'sketchbot models fetch'")
                from torchvision.models.segmentation import deeplabv3_mobilenet_v3_large

                w = self._weights()
                self._transforms = w.transforms()
                self._model = deeplabv3_mobilenet_v3_large(weights=w).eval().to(self.device)
            return self._model

    def label_map(self, rgba: np.ndarray) -> np.ndarray:
        """Per-pixel VOC class index (H x W int), the dissertation's 2-D label matrix."""
        import torch

        model = self._load()
        x = torch.from_numpy(np.ascontiguousarray(rgba[:, :, :3])).permute(2, 0, 1)
        batch = self._transforms(x).unsqueeze(0).to(self.device)  # type: ignore[misc]
        with torch.no_grad():
            out = model(batch)["out"][0]
        lab = out.argmax(0).byte().cpu().numpy()
        return cv2.resize(lab, (rgba.shape[1], rgba.shape[0]), interpolation=cv2.INTER_NEAREST)

    def detect(self, label: str, candidate: Candidate, fetched: Fetched) -> Detection:
        lab = self.label_map(_photo(fetched, self.max_side))
        counts = np.bincount(lab.ravel(), minlength=len(VOC_CLASSES)) / lab.size
        found = tuple(VOC_CLASSES[i] for i in np.flatnonzero(counts >= MIN_CLASS_AREA) if i > 0)
        want = voc_class(label)
        if want in found and label not in found:
            found = (*found, label)  # the VOC class stands for the library label (person -> man)
        return Detection(labels=found, verified=True)

    def segment(self, label: str, candidate: Candidate, fetched: Fetched) -> tuple[Fetched, bool]:
        want = voc_class(label)
        if want is None:
            raise FetchError(f"{label!r} is not a PASCAL VOC class")
        rgba = _photo(fetched, self.max_side)
        return cutout_from_mask(rgba, self.label_map(rgba) == VOC_CLASSES.index(want)), True


class PhotoSegmenter:
    """Curated pictures keep their alpha; photos: DeepLab for VOC labels when available, else GrabCut."""

    def __init__(self, deeplab: DeepLabSegmenter | None = None, grabcut: GrabCutSegmenter | None = None) -> None:
        self.deeplab = deeplab if deeplab is not None else (DeepLabSegmenter() if DeepLabSegmenter.available()
                                                            else None)
        self.grabcut = grabcut or GrabCutSegmenter()

    def segment(self, label: str, candidate: Candidate, fetched: Fetched) -> tuple[Fetched, bool]:
        if candidate.curated:
            return fetched, True
        if self.deeplab is not None and voc_class(label) is not None:
            return self.deeplab.segment(label, candidate, fetched)
        return self.grabcut.segment(label, candidate, fetched)


__all__ = ["VOC_CLASSES", "DeepLabSegmenter", "GrabCutSegmenter", "PhotoSegmenter", "TitleDetector",
           "cutout_from_mask", "voc_class"]
