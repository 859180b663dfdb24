"""Image metrics of the fidelity benchmark (numpy only), and a command that
compares two EXRs with them:

    python3 metrics.py TEST.exr REFERENCE.exr

The reference's alpha (> 0.5) is the mask, as in `make fidelity`.
"""
import sys

import numpy as np


def load_exr(path):
    """An EXR as float32 H x W x C (C = 3 or 4), through OpenImageIO."""
    import OpenImageIO as oiio

    buf = oiio.ImageBuf(path)
    if buf.has_error:
        raise SystemExit("%s: %s" % (path, buf.geterror()))
    return buf.get_pixels(oiio.FLOAT)


def relative_rmse(test, reference, mask):
    """sqrt(mean((t - r)^2)) / sqrt(mean(r^2)) over the masked pixels' linear
    RGB: 0 is identical, 1 is an error as large as the reference itself."""
    t = test[mask][:, :3].astype(np.float64)
    r = reference[mask][:, :3].astype(np.float64)
    return float(np.sqrt(np.mean((t - r) ** 2)) / np.sqrt(np.mean(r ** 2)))


def display_luminance(rgb):
    """Rec.709 luminance of the image clipped to [0, 1], sRGB-encoded: what
    a display shows, which is what SSIM was designed for."""
    y = np.clip(rgb[..., :3], 0.0, 1.0) @ np.array([0.2126, 0.7152, 0.0722])
    return np.where(y <= 0.0031308, 12.92 * y, 1.055 * y ** (1.0 / 2.4) - 0.055)


def _gaussian_filter_valid(image, sigma=1.5, size=11):
    """Separable 11x11 Gaussian window of Wang et al. 2004, only where the
    window lies inside the image (MATLAB filter2 'valid')."""
    x = np.arange(size) - (size - 1) / 2.0
    w = np.exp(-x ** 2 / (2.0 * sigma ** 2))
    w /= w.sum()
    rows = np.apply_along_axis(lambda r: np.convolve(r, w, mode="valid"), 1, image)
    return np.apply_along_axis(lambda c: np.convolve(c, w, mode="valid"), 0, rows)


def ssim(x, y, k1=0.01, k2=0.03, dynamic_range=1.0):
    """Mean SSIM (Wang, Bovik, Sheikh, Simoncelli 2004) of two grey images
    in [0, 1], Gaussian window sigma 1.5, 11x11, K1 = 0.01, K2 = 0.03."""
    c1 = (k1 * dynamic_range) ** 2
    c2 = (k2 * dynamic_range) ** 2
    x = x.astype(np.float64)
    y = y.astype(np.float64)
    mu_x = _gaussian_filter_valid(x)
    mu_y = _gaussian_filter_valid(y)
    var_x = _gaussian_filter_valid(x * x) - mu_x ** 2
    var_y = _gaussian_filter_valid(y * y) - mu_y ** 2
    cov = _gaussian_filter_valid(x * y) - mu_x * mu_y
    ssim_map = ((2 * mu_x * mu_y + c1) * (2 * cov + c2)) / (
        (mu_x ** 2 + mu_y ** 2 + c1) * (var_x + var_y + c2))
    return float(ssim_map.mean())


def masked_ssim(test, reference, mask, half_window=5):
    """SSIM of display luminance over the mask's bounding box: the box grown
    by the window's half width (clamped to the frame), so that each window
    of the 'valid' filter is centred on a pixel of the box. The background
    outside the box, black in both, would only inflate the score."""
    rows = np.flatnonzero(mask.any(axis=1))
    cols = np.flatnonzero(mask.any(axis=0))
    top = max(rows[0] - half_window, 0)
    bottom = min(rows[-1] + 1 + half_window, mask.shape[0])
    left = max(cols[0] - half_window, 0)
    right = min(cols[-1] + 1 + half_window, mask.shape[1])
    crop = (slice(top, bottom), slice(left, right))
    return ssim(display_luminance(test[crop]), display_luminance(reference[crop]))


def compare(test, reference, mask):
    return {"relative_rmse": relative_rmse(test, reference, mask),
            "ssim": masked_ssim(test, reference, mask)}


def main(argv):
    if len(argv) != 3:
        raise SystemExit(__doc__)
    test, reference = load_exr(argv[1]), load_exr(argv[2])
    result = compare(test, reference, reference[..., 3] > 0.5)
    print("relative RMSE %.4f  SSIM %.4f" % (result["relative_rmse"], result["ssim"]))


if __name__ == "__main__":
    main(sys.argv)
