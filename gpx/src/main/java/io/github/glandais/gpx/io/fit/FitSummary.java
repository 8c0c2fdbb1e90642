package io.github.glandais.gpx.io.fit;

/**
 * The figures of a lap/session summary, computed once from the columns the writer encodes (model
 * units). Averages are arithmetic means over the points that carry the value; {@code NaN} when no
 * point does.
 */
final class FitSummary {

    long startFitS = FitRecords.NO_TIME;
    long endFitS = FitRecords.NO_TIME;
    /** Last timed point minus first, seconds. */
    double elapsedS = Double.NaN;
    /** Sum over the segments of their own duration (pauses between segments excluded), seconds. */
    double timerS = Double.NaN;

    double distanceM;
    /** Sum of the positive (negative) elevation steps between consecutive points, metres. */
    double ascentM = Double.NaN;

    double descentM = Double.NaN;
    double avgSpeedMs = Double.NaN;
    double maxSpeedMs = Double.NaN;
    double avgHrBpm = Double.NaN;
    double maxHrBpm = Double.NaN;
    double avgCadenceRpm = Double.NaN;
    double maxCadenceRpm = Double.NaN;
    double avgPowerW = Double.NaN;
    double maxPowerW = Double.NaN;
    double avgTemperatureC = Double.NaN;
    double maxTemperatureC = Double.NaN;

    /**
     * @param fitTime whole-second FIT timestamps, {@link FitRecords#NO_TIME} where missing, ascending
     * @param segment segment index per point
     * @param distM cumulative distance per point, metres
     * @param eleM elevation per point, NaN where missing
     * @param speedMs speed per point, NaN where missing
     * @param hr heart rate per point
     * @param cad cadence per point
     * @param power power per point
     * @param temp temperature per point
     */
    static FitSummary of(
            long[] fitTime,
            int[] segment,
            double[] distM,
            double[] eleM,
            double[] speedMs,
            double[] hr,
            double[] cad,
            double[] power,
            double[] temp) {
        FitSummary s = new FitSummary();
        int n = fitTime.length;
        s.distanceM = n == 0 ? 0 : distM[n - 1];
        long segStart = FitRecords.NO_TIME;
        long prevTime = FitRecords.NO_TIME;
        int prevSeg = -1;
        double timer = 0;
        for (int i = 0; i < n; i++) {
            long t = fitTime[i];
            if (t == FitRecords.NO_TIME) {
                continue;
            }
            if (s.startFitS == FitRecords.NO_TIME) {
                s.startFitS = t;
            }
            s.endFitS = t;
            if (segment[i] != prevSeg) {
                if (segStart != FitRecords.NO_TIME) {
                    timer += prevTime - segStart;
                }
                segStart = t;
                prevSeg = segment[i];
            }
            prevTime = t;
        }
        if (s.startFitS != FitRecords.NO_TIME) {
            timer += prevTime - segStart;
            s.elapsedS = s.endFitS - s.startFitS;
            s.timerS = timer;
            if (timer > 0) {
                s.avgSpeedMs = s.distanceM / timer;
            }
        }
        double up = 0;
        double down = 0;
        double last = Double.NaN;
        boolean anyEle = false;
        for (int i = 0; i < n; i++) {
            double e = eleM[i];
            if (Double.isNaN(e)) {
                continue;
            }
            if (anyEle) {
                double d = e - last;
                if (d > 0) {
                    up += d;
                } else {
                    down -= d;
                }
            }
            anyEle = true;
            last = e;
        }
        if (anyEle) {
            s.ascentM = up;
            s.descentM = down;
        }
        double[] st = stats(speedMs);
        s.maxSpeedMs = st[1];
        if (Double.isNaN(s.avgSpeedMs)) {
            s.avgSpeedMs = st[0];
        }
        st = stats(hr);
        s.avgHrBpm = st[0];
        s.maxHrBpm = st[1];
        st = stats(cad);
        s.avgCadenceRpm = st[0];
        s.maxCadenceRpm = st[1];
        st = stats(power);
        s.avgPowerW = st[0];
        s.maxPowerW = st[1];
        st = stats(temp);
        s.avgTemperatureC = st[0];
        s.maxTemperatureC = st[1];
        return s;
    }

    /** @return {mean, max} of the non-NaN values, NaNs when there is none */
    private static double[] stats(double[] v) {
        double sum = 0;
        double max = Double.NEGATIVE_INFINITY;
        int count = 0;
        for (double x : v) {
            if (!Double.isNaN(x)) {
                sum += x;
                max = Math.max(max, x);
                count++;
            }
        }
        return count == 0 ? new double[] {Double.NaN, Double.NaN} : new double[] {sum / count, max};
    }
}
