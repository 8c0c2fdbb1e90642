package io.github.glandais.gpx.hr;

import io.github.glandais.gpx.data.GPXPath;
import io.github.glandais.gpx.data.PropertyKeys;
import java.util.List;
import java.util.Locale;

/**
 * Run by {@link WithoutNativesTest} in a JVM whose class path lacks the OpenBLAS/JavaCPP jars (and,
 * for {@code simulate}, Smile too). Prints one result line on standard output; any failure is an
 * exception and a non-zero exit.
 */
final class WithoutNativesMain {

    private WithoutNativesMain() {}

    public static void main(String[] args) {
        for (String absent : new String[] {"org.bytedeco.openblas.global.openblas", "org.bytedeco.javacpp.Loader"}) {
            try {
                Class.forName(absent, false, WithoutNativesMain.class.getClassLoader());
                throw new AssertionError(absent + " is on the class path");
            } catch (ClassNotFoundException expected) {
                // the point of the test
            }
        }
        GPXPath ride = SyntheticRides.randomPowerRide(3600, 7);
        switch (args[0]) {
            case "simulate" -> {
                HRSimulator.withDefaultModel().simulateHeartRate(ride);
                double[] hr = ride.values(PropertyKeys.heartRate);
                double sum = 0;
                for (double h : hr) {
                    sum += h;
                }
                System.out.printf(Locale.ROOT, "simulated %d points, mean %.1f bpm", hr.length, sum / hr.length);
                // the personal model is fitted and simulated without Smile at all
                PersonalHRModel own = new PersonalHRCalibrator().calibrate(ride, "ride", 1200);
                own.simulateHeartRate(ride.copy());
                System.out.printf(Locale.ROOT, ", personal %.3f bpm/W%n", own.bpmPerW());
            }
            case "train" -> {
                HRSimulator.withDefaultModel().simulateHeartRate(ride);
                try {
                    new HRSimulator().train(List.of(ride));
                    System.out.println("trained without natives");
                } catch (IllegalStateException e) {
                    System.out.println("refused: " + e.getMessage());
                }
            }
            default -> throw new IllegalArgumentException("simulate or train, was " + args[0]);
        }
    }
}
