#!/usr/bin/env python3
# tests/bench/bench_anim_check.py — bench-anim's geometry check (bench_anim.sh with CHECK=1): do
# md3render and Cycles render the same moving geometry, with and without deformation blur? Reads
# four float FITS images of one frame (RGB, from oiiotool): md3render unblurred, md3render blurred, Cycles
# unblurred, Cycles blurred, all at high spp. Prints markdown:
#   * image means (mean of R, G, B) and md3render's difference to Cycles in %, per blur mode;
#   * the same per tile of a 4x4 grid (the largest |difference| and the whole grid for the blur mode);
#   * the motion region: pixels (after a 4x4 box average, which divides the noise by 4) where either
#     renderer's blurred image differs from its unblurred one by more than 0.02; there, the mean
#     |blur - no blur| of each renderer, the mean |md3render - Cycles| per mode, and the mean
#     |(m_blur - m_none) - (c_blur - c_none)|, the part of the blur the renderers disagree on
#     (their common bias cancels in it).
# Exits 1 when Cycles' blur changes the motion region by less than half of md3render's (no blur
# happened on the Cycles side), or when the blurred images' means differ by more than 2 %.
#   bench_anim_check.py m_none.fits m_blur.fits c_none.fits c_blur.fits
import sys

import numpy


def read_fits(path):
    """An RGB float FITS as oiiotool writes it (`-d float -o x.fits`): 80-character header cards up
    to END, then big-endian float32 pixels, bottom row first; the data are the file's last bytes."""
    with open(path, "rb") as f:
        raw = f.read()
    cards = {}
    for i in range(0, len(raw), 80):
        card = raw[i:i + 80].decode("ascii", "replace")
        if card.startswith("END"):
            break
        if "=" in card:
            key, value = card.split("=", 1)
            cards[key.strip()] = value.split("/")[0].strip()
    if cards.get("BITPIX") != "-32" or cards.get("NAXIS") != "3" or cards.get("NAXIS1") != "3":
        raise RuntimeError("%s: not a float RGB FITS (%s)" % (path, cards))
    width, height = int(cards["NAXIS2"]), int(cards["NAXIS3"])
    n = width * height * 3 * 4
    data = numpy.frombuffer(raw[len(raw) - n:], dtype=">f4").reshape(height, width, 3)
    return data[::-1].astype(numpy.float64)


def box(img, n):
    h, w = img.shape[0] // n * n, img.shape[1] // n * n
    return img[:h, :w].reshape(h // n, n, w // n, n, -1).mean(axis=(1, 3))


def pct(a, b):
    return 100.0 * (a - b) / b


m0, mb, c0, cb = (read_fits(p) for p in sys.argv[1:5])
if not (m0.shape == mb.shape == c0.shape == cb.shape):
    raise RuntimeError("image sizes differ")
print("| image | md3render mean | Cycles mean | md3render vs Cycles |")
print("|---|---:|---:|---:|")
for name, m, c in (("no blur", m0, c0), ("3-step blur", mb, cb)):
    print("| %s | %.5f | %.5f | %+.2f %% |" % (name, m.mean(), c.mean(), pct(m.mean(), c.mean())))

grid = 4
h, w = m0.shape[0] // grid, m0.shape[1] // grid
tiles = {}
for name, m, c in (("no blur", m0, c0), ("3-step blur", mb, cb)):
    tiles[name] = [[pct(m[i * h:(i + 1) * h, j * w:(j + 1) * w].mean(), c[i * h:(i + 1) * h, j * w:(j + 1) * w].mean())
                    for j in range(grid)] for i in range(grid)]
print()
print("Tiles (%dx%d grid of %dx%d px): largest |md3render - Cycles| of a tile mean: no blur %.2f %%, 3-step blur %.2f %%."
      % (grid, grid, w, h, max(abs(v) for r in tiles["no blur"] for v in r),
         max(abs(v) for r in tiles["3-step blur"] for v in r)))
print("With blur, per tile (top row first), md3render vs Cycles in %:")
print()
for row in tiles["3-step blur"]:
    print("    " + "  ".join("%+6.2f" % v for v in row))

k = 4
s0, sb, t0, tb = (box(x, k) for x in (m0, mb, c0, cb))
dm, dc = (sb - s0).mean(axis=2), (tb - t0).mean(axis=2)
mask = (numpy.abs(dm) > 0.02) | (numpy.abs(dc) > 0.02)
if not mask.any():
    raise RuntimeError("no pixel changes with blur on either side: nothing moves in this frame?")
blur_m, blur_c = numpy.abs(dm[mask]).mean(), numpy.abs(dc[mask]).mean()
diff_0 = numpy.abs((s0 - t0).mean(axis=2)[mask]).mean()
diff_b = numpy.abs((sb - tb).mean(axis=2)[mask]).mean()
disagree = numpy.abs(dm - dc)[mask].mean()
print()
print("Motion region (%dx%d box average; |blur - no blur| > 0.02 on either side): %d of %d cells (%.1f %%)."
      % (k, k, mask.sum(), mask.size, 100.0 * mask.mean()))
print()
print("| in the motion region, mean of | value |")
print("|---|---:|")
print("| md3render: |blur - no blur| | %.4f |" % blur_m)
print("| Cycles: |blur - no blur| | %.4f |" % blur_c)
print("| no blur: |md3render - Cycles| | %.4f |" % diff_0)
print("| blur: |md3render - Cycles| | %.4f |" % diff_b)
print("| |(md3render blur - no blur) - (Cycles blur - no blur)| | %.4f (%.0f %% of md3render's blur) |"
      % (disagree, 100.0 * disagree / blur_m))
failed = []
if blur_c < 0.5 * blur_m:
    failed.append("Cycles' blur changes the motion region by %.4f, md3render's by %.4f: Cycles does not blur" % (blur_c, blur_m))
if abs(pct(mb.mean(), cb.mean())) > 2.0:
    failed.append("the blurred means differ by %.2f %%" % pct(mb.mean(), cb.mean()))
print()
print("Result: " + ("FAILED: " + "; ".join(failed) if failed else "the blur happens on both sides and agrees (figures above)."))
sys.exit(1 if failed else 0)
