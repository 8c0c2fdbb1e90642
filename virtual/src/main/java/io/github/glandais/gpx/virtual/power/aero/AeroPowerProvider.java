package io.github.glandais.gpx.virtual.power.aero;

import io.github.glandais.gpx.data.Point;
import io.github.glandais.gpx.virtual.Course;
import io.github.glandais.gpx.virtual.power.PowerProvider;
import io.github.glandais.gpx.virtual.power.aero.wind.Wind;

/**
 * Aerodynamic drag, with the course's {@link AeroProvider} coefficient {@code k = Cd·A·ρ/2} and its
 * wind provider.
 *
 * <p>Still air: {@code P = -k·v³}. With a wind of speed w coming from the direction ψ (0 = north, π/2 =
 * east) and a rider of speed u travelling along the bearing β, Isvan (2011) equations 21, 22, 24 and
 * 28 with μ = 1.2:
 *
 * <pre>
 * α  = ψ − β                     (0: riding straight into the wind)
 * l1 = u + w·cos α               (air speed along the direction of travel)
 * l3 = u² + w² + 2·u·w·cos α     (apparent wind speed squared)
 * l4 = l1² / l3
 * λ  = l4 + μ·(1 − l4)
 * P  = −k·λ·√l3·l1·u
 * </pre>
 *
 * A headwind (α = 0) gives {@code -k·(u+w)²·u}, a tailwind (α = π) {@code -k·(u−w)·|u−w|·u}; when the
 * apparent wind is zero (l3 = 0) the drag is zero. A missing (NaN) bearing counts as north.
 */
public final class AeroPowerProvider implements PowerProvider {

    /** Crosswind-to-headwind drag ratio of a cyclist (Isvan's μ). */
    public static final double MU = 1.2;

    /** A stateless provider. */
    public AeroPowerProvider() {}

    @Override
    public double getPowerW(Course course, Point location) {
        double aeroCoef = course.getAeroProvider().getAeroCoef(course, location);
        Wind wind = course.getWindProvider().getWind(course, location);
        double speed = location.getSpeed();
        if (wind.windSpeed() == 0) {
            return -aeroCoef * speed * speed * speed;
        }
        return computePAirWithWind(aeroCoef, speed, location.getBearing(), wind.windSpeed(), wind.windDirection());
    }

    /**
     * The drag power with wind (Isvan's model, see the class comment).
     *
     * @param aeroCoef {@code Cd·A·ρ/2}, kg/m
     * @param speed rider speed, m/s
     * @param bearing direction of travel, radians clockwise from north (NaN counts as 0)
     * @param windSpeed wind speed, m/s
     * @param windDirection where the wind comes from, radians clockwise from north
     * @return the drag power, watts (negative when the air slows the rider)
     */
    public static double computePAirWithWind(
            double aeroCoef, double speed, double bearing, double windSpeed, double windDirection) {
        double windDirectionAsBearing = windDirection;
        double alpha = windDirectionAsBearing - (Double.isNaN(bearing) ? 0.0 : bearing);
        double cosAlpha = Math.cos(alpha);
        double l1 = speed + windSpeed * cosAlpha;
        double l2 = l1 * l1;
        double l3 = speed * speed + windSpeed * windSpeed + 2 * speed * windSpeed * cosAlpha;
        if (!(l3 > 1e-12)) {
            return 0.0;
        }
        double l4 = l2 / l3;
        double lambda = l4 + MU * (1 - l4);
        return -aeroCoef * lambda * Math.sqrt(l3) * l1 * speed;
    }
}
