#!/usr/bin/env python3
"""Compare the outputs of one conformance program on two sides (standard library only).

Usage:
  compare.py dir A_DIR B_DIR [--diff-dir D]   compare every image (.pam preferred, else .ppm) and .txt
                                              report; prints one line of key=value fields (see below)
  compare.py png IN.ppm|IN.pam OUT.png         convert for viewing

Image metric, per pixel: the largest absolute channel difference (R,G,B and, for .pam, A).
  within = share of pixels whose largest difference is <= 1 (i.e. within 1/255)
  max    = largest channel difference over all pixels
  mean   = mean absolute channel difference over all channels and pixels
Reports: compared line by line; a line is equal if the text is identical, or if it has the same
tokens and every differing token is a number within 1e-6 relative (1e-9 absolute) of the other.
"""
import os
import struct
import sys
import zlib


def read_image(path):
    """Return (width, height, channels, bytes) for binary PPM (P6) or PAM (P7)."""
    with open(path, 'rb') as f:
        data = f.read()
    if data.startswith(b'P7'):
        end = data.index(b'ENDHDR\n') + len(b'ENDHDR\n')
        hdr = {}
        for line in data[:end].decode('ascii').splitlines()[1:]:
            parts = line.split()
            if len(parts) >= 2:
                hdr[parts[0]] = parts[1]
        w, h, c = int(hdr['WIDTH']), int(hdr['HEIGHT']), int(hdr['DEPTH'])
        return w, h, c, data[end:end + w * h * c]
    if data.startswith(b'P6'):
        fields, pos = [], 2
        while len(fields) < 3:
            while data[pos:pos + 1].isspace():
                pos += 1
            if data[pos:pos + 1] == b'#':
                pos = data.index(b'\n', pos)
                continue
            start = pos
            while not data[pos:pos + 1].isspace():
                pos += 1
            fields.append(int(data[start:pos]))
        pos += 1
        w, h = fields[0], fields[1]
        return w, h, 3, data[pos:pos + w * h * 3]
    raise ValueError('not a P6/P7 file: ' + path)


def write_ppm(path, w, h, rgb):
    with open(path, 'wb') as f:
        f.write(b'P6\n%d %d\n255\n' % (w, h))
        f.write(bytes(rgb))


def write_png(path, w, h, c, pix):
    ctype = {3: 2, 4: 6}[c]
    raw = b''.join(b'\x00' + pix[y * w * c:(y + 1) * w * c] for y in range(h))

    def chunk(t, d):
        return struct.pack('>I', len(d)) + t + d + struct.pack('>I', zlib.crc32(t + d) & 0xffffffff)
    with open(path, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n')
        f.write(chunk(b'IHDR', struct.pack('>IIBBBBB', w, h, 8, ctype, 0, 0, 0)))
        f.write(chunk(b'IDAT', zlib.compress(raw, 6)))
        f.write(chunk(b'IEND', b''))


def compare_images(pa, pb, diff_path=None):
    """Return dict(pixels, within, max, sum) or raise ValueError on size mismatch."""
    wa, ha, ca, a = read_image(pa)
    wb, hb, cb, b = read_image(pb)
    if (wa, ha, ca) != (wb, hb, cb):
        raise ValueError('size mismatch %dx%dx%d vs %dx%dx%d' % (wa, ha, ca, wb, hb, cb))
    n = wa * ha
    d = bytes(abs(x - y) for x, y in zip(a, b))
    total = sum(d)
    mx = max(d) if d else 0
    within = n
    diff_rgb = None
    if mx > 1:
        within = 0
        diff_rgb = bytearray(n * 3)
        for i in range(n):
            px = d[i * ca:(i + 1) * ca]
            m = max(px)
            if m <= 1:
                within += 1
            for k in range(3):
                diff_rgb[i * 3 + k] = min(255, px[k] * 16)
            if ca == 4 and px[3] > 1:       # alpha-only differences show as magenta
                diff_rgb[i * 3] = max(diff_rgb[i * 3], min(255, px[3] * 16))
                diff_rgb[i * 3 + 2] = max(diff_rgb[i * 3 + 2], min(255, px[3] * 16))
    if diff_path and diff_rgb is not None:
        write_ppm(diff_path, wa, ha, diff_rgb)
    return {'pixels': n, 'within': within, 'max': mx, 'sum': total, 'channels': n * ca}


def _num(t):
    try:
        return float(t)
    except ValueError:
        return None


def lines_equal(la, lb):
    if la == lb:
        return True
    ta, tb = la.split(), lb.split()
    if len(ta) != len(tb):
        return False
    for x, y in zip(ta, tb):
        if x == y:
            continue
        fx, fy = _num(x), _num(y)
        if fx is None or fy is None:
            return False
        if abs(fx - fy) > max(1e-9, 1e-6 * max(abs(fx), abs(fy))):
            return False
    return True


def list_outputs(d):
    out = {}
    if os.path.isdir(d):
        for f in sorted(os.listdir(d)):
            base, ext = os.path.splitext(f)
            if ext in ('.ppm', '.pam', '.txt'):
                out.setdefault(base, {})[ext] = os.path.join(d, f)
    return out


def compare_dirs(da, db, diff_dir=None):
    oa, ob = list_outputs(da), list_outputs(db)
    problems = []
    pixels = within = total = channels = 0
    mx = 0
    lines_eq = lines_total = 0
    first_diff_line = None
    names = sorted(set(oa) | set(ob))
    for name in names:
        ea, eb = oa.get(name, {}), ob.get(name, {})
        for ext in ('.ppm', '.pam', '.txt'):
            if (ext in ea) != (ext in eb):
                problems.append('%s%s missing on %s side' % (name, ext, 'B' if ext in ea else 'A'))
        img_ext = '.pam' if ('.pam' in ea and '.pam' in eb) else '.ppm'
        if img_ext in ea and img_ext in eb:
            dp = os.path.join(diff_dir, name + '.diff.ppm') if diff_dir else None
            try:
                r = compare_images(ea[img_ext], eb[img_ext], dp)
            except (ValueError, OSError, KeyError, IndexError) as e:
                problems.append('%s: %s' % (name, e))
                continue
            pixels += r['pixels']
            within += r['within']
            total += r['sum']
            channels += r['channels']
            mx = max(mx, r['max'])
        if '.txt' in ea and '.txt' in eb:
            with open(ea['.txt'], errors='replace') as f:
                la = f.read().splitlines()
            with open(eb['.txt'], errors='replace') as f:
                lb = f.read().splitlines()
            lines_total += max(len(la), len(lb))
            for i in range(max(len(la), len(lb))):
                x = la[i] if i < len(la) else '<missing>'
                y = lb[i] if i < len(lb) else '<missing>'
                if lines_equal(x, y):
                    lines_eq += 1
                elif first_diff_line is None:
                    first_diff_line = '%s.txt:%d: A[%s] B[%s]' % (name, i + 1, x, y)
    if not names:
        problems.append('no output')
    pct = 100.0 * within / pixels if pixels else 100.0
    mean = total / channels if channels else 0.0
    return {
        'images_pixels': pixels, 'within_pct': pct, 'max': mx, 'mean': mean,
        'lines_eq': lines_eq, 'lines_total': lines_total,
        'first_diff_line': first_diff_line, 'problems': problems,
    }


def main(argv):
    if len(argv) >= 4 and argv[1] == 'png':
        w, h, c, pix = read_image(argv[2])
        write_png(argv[3], w, h, c, pix)
        return 0
    if len(argv) >= 4 and argv[1] == 'dir':
        diff_dir = None
        if '--diff-dir' in argv:
            diff_dir = argv[argv.index('--diff-dir') + 1]
            os.makedirs(diff_dir, exist_ok=True)
        r = compare_dirs(argv[2], argv[3], diff_dir)
        # one machine-readable line, tab separated key=value
        print('\t'.join([
            'pixels=%d' % r['images_pixels'],
            'within=%.4f' % r['within_pct'],
            'max=%d' % r['max'],
            'mean=%.4f' % r['mean'],
            'lines=%d/%d' % (r['lines_eq'], r['lines_total']),
            'problems=%s' % ('; '.join(r['problems'])),
            'firstdiff=%s' % (r['first_diff_line'] or ''),
        ]))
        return 0
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main(sys.argv))
