#!/usr/bin/python3
"""helix-analyze validate as a user runs it, on the Helisim Puma: the text table, --json and a bad reference.

    validate_cli_check.py HELIX_ANALYZE SOURCE_DIR

Checks that the JSON has every reference airspeed converged, that its totals are the sums of its points,
that every derivative's ratio and sign follow from its two values (null where the reference is zero: a term
the reference model leaves out), that every unmatched mode and no matched one lists its closest single
substitutions, nearest first, that the text table prints the same comparison and the same totals, and
that a missing reference file is a one-line error naming it with a non-zero exit. Prints
"validate_cli_check: ok" and exits 0, or prints what differs and exits 1.
"""
import json
import math
import re
import subprocess
import sys

TOLERANCE = 0.25  # analysis::kKeyDerivativeTolerance


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    exe, src = sys.argv[1], sys.argv[2]
    args = [exe, 'validate', '--config', src + '/config/validation/puma_helisim.xml',
            '--reference', src + '/config/validation/helisim_puma_linear.json']
    bad = []
    run = subprocess.run(args + ['--json'], capture_output=True, text=True)
    if run.returncode != 0:
        print(run.stderr)
        return 1
    d = json.loads(run.stdout)
    points = d['points']
    if [p['airspeed_kt'] for p in points] != [0, 40, 80, 120] or not all(p['converged'] for p in points):
        bad.append('points: airspeeds %s, converged %s' % ([p['airspeed_kt'] for p in points],
                                                            [p['converged'] for p in points]))
    for k in ('key_agree', 'key_total', 'modes_matched', 'modes_total'):
        if d['summary'][k] != sum(p['summary'][k] for p in points):
            bad.append('summary.%s %s is not the sum of the points\' %s' % (k, d['summary'][k], k))
    if (d['summary']['key_total'], d['summary']['modes_total']) != (56, 20):
        bad.append('summary: %d key derivatives, %d modes (expected 56, 20)' % (d['summary']['key_total'],
                                                                              d['summary']['modes_total']))
    zero_reference = 0
    for p in points:
        for x in p['derivatives']:
            where = '%g kt %s' % (p['airspeed_kt'], x['name'])
            h, r = x['helix'], x['reference']
            if r == 0.0:
                zero_reference += 1
                if x['ratio'] is not None or x['same_sign'] is not None or x['agrees']:
                    bad.append('%s: reference 0, yet ratio %s, same_sign %s, agrees %s' %
                               (where, x['ratio'], x['same_sign'], x['agrees']))
                continue
            same = (h > 0) == (r > 0) and h != 0.0
            if not math.isclose(x['ratio'], h / r, rel_tol=1e-12) or x['same_sign'] != same:
                bad.append('%s: ratio %s, same_sign %s for %g / %g' % (where, x['ratio'], x['same_sign'], h, r))
            if x['agrees'] != (same and abs(h / r - 1.0) <= TOLERANCE):
                bad.append('%s: agrees %s for ratio %g' % (where, x['agrees'], h / r))
    for p in points:
        for m in p['modes']:
            where = '%g kt %s' % (p['airspeed_kt'], m['mode'])
            subs = m.get('closest_substitutions')
            if m['matched']:
                if subs is not None:
                    bad.append('%s: matched, yet it lists substitutions' % where)
                continue
            distances = [x['distance'] for x in subs or []]
            if len(distances) != 3 or distances != sorted(distances):
                bad.append('%s: substitutions %s (three, nearest first expected)' % (where, subs))
    if zero_reference == 0:
        bad.append('no derivative with a zero reference: the null case was not exercised')

    text = subprocess.run(args, capture_output=True, text=True)
    total = re.search(r'^total: (\d+)/(\d+) key derivatives .* (\d+)/(\d+) modes matched$', text.stdout, re.M)
    s = d['summary']
    if text.returncode != 0 or not total or [int(g) for g in total.groups()] != [s['key_agree'], s['key_total'],
                                                                                  s['modes_matched'], s['modes_total']]:
        bad.append('text: exit %d, total line %s against the JSON summary %s' %
                   (text.returncode, total.group(0) if total else None, s))
    if d['summary']['modes_matched'] < d['summary']['modes_total'] and \
            'unmatched modes with one reference derivative' not in text.stdout:
        bad.append('text: no list of the unmatched modes\' substitutions')
    xr = re.search(r'^Xr\s+\S+\s+0\s+-\s+-\s*$', text.stdout, re.M)
    if not xr:
        bad.append('text: Xr (reference 0) is not printed with "-" for its ratio and sign')

    missing = subprocess.run(args[:-1] + [src + '/no_such_reference.json'], capture_output=True, text=True)
    if (missing.returncode == 0 or 'no_such_reference.json: cannot open the file: No such file or directory'
            not in missing.stderr or len(missing.stderr.strip().splitlines()) != 1):
        bad.append('a missing reference: exit %d, stderr %r' % (missing.returncode, missing.stderr))

    for line in bad:
        print('validate_cli_check: ' + line)
    if bad:
        return 1
    print('validate_cli_check: ok')
    return 0


if __name__ == '__main__':
    sys.exit(main())
