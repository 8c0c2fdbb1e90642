/**
 * The virtual ride: power providers, the speed solver, {@code VirtualizeService} and {@code
 * GPXEnhancer} (elevation fix, virtual ride, simulated heart rate).
 */
module io.github.glandais.gpx2web.virtual {
    requires transitive io.github.glandais.gpx2web.gpx;
    requires transitive io.github.glandais.gpx2web.hr;
    requires transitive com.fasterxml.jackson.databind;
    requires org.slf4j;

    exports io.github.glandais.gpx.virtual;
    exports io.github.glandais.gpx.virtual.batch;
    exports io.github.glandais.gpx.virtual.power;
    exports io.github.glandais.gpx.virtual.power.aero;
    exports io.github.glandais.gpx.virtual.power.aero.wind;
    exports io.github.glandais.gpx.virtual.power.cyclist;
    exports io.github.glandais.gpx.virtual.power.grav;
    exports io.github.glandais.gpx.virtual.power.rolling;
    exports io.github.glandais.gpx.virtual.rider;

    // Jackson binds the rider profile file (RiderProfile.ProfileFile) by reflection
    opens io.github.glandais.gpx.virtual.rider to
            com.fasterxml.jackson.databind;
}
