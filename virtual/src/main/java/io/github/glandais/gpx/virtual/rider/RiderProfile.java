package io.github.glandais.gpx.virtual.rider;

import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import io.github.glandais.gpx.util.AtomicFiles;
import io.github.glandais.gpx.util.Checks;
import io.github.glandais.gpx.virtual.Bike;
import io.github.glandais.gpx.virtual.Constants;
import io.github.glandais.gpx.virtual.Cyclist;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;

/**
 * Your own rider: what a virtual ride needs to know about a real cyclist, and where each value came
 * from. Immutable and validated; stored as JSON ({@value #FORMAT}, version {@value #FORMAT_VERSION},
 * see {@code docs/virtual.md}), read with {@link #read(Path)} and written with {@link #write(Path)}.
 *
 * <p>The resistance factor multiplies the rolling and aerodynamic resistances (CdA and Crr) of the
 * ride; {@code calibrate --method timematch} solves for it. Unknown values are NaN ({@code null} in
 * the JSON): the maximum and threshold powers.
 *
 * @param massKg total mass, rider and bike, kg, in [{@value Cyclist#MIN_MASS_KG}, {@value
 *     Cyclist#MAX_MASS_KG}]
 * @param cdAM2 drag area Cd·A, m², in (0, {@value #MAX_CDA_M2}]
 * @param crr rolling resistance coefficient, in [0, {@value #MAX_CRR}]
 * @param efficiency drivetrain efficiency, in [{@value Bike#MIN_EFFICIENCY}, 1]
 * @param airDensity the air-density rule, not {@code null}
 * @param resistanceFactor multiplies CdA and Crr, in [{@value #MIN_FACTOR}, {@value #MAX_FACTOR}]
 * @param maxPowerW the most power the rider gives, W at the pedals, in (0, {@value
 *     Cyclist#MAX_POWER_W}], NaN when unknown
 * @param thresholdPowerW functional threshold power, W, in (0, {@value Cyclist#MAX_POWER_W}], NaN
 *     when unknown
 * @param hrOffsetBpm added to the population heart-rate model's prediction, bpm, in [−{@value
 *     #MAX_HR_OFFSET_BPM}, {@value #MAX_HR_OFFSET_BPM}]
 * @param sources where each value came from, by JSON field name ({@code "default"}, {@code "option
 *     --mass"}, {@code "calibrate timematch on ride.fit"}…); copied, a field absent means {@code
 *     "default"}
 * @param calibration the figures and warnings of the calibration that made the profile, {@code null}
 *     when none
 * @param heartRateModel the personal heart-rate model, as its own JSON (read by the {@code hr}
 *     module's personal model class), {@code null} when none; deep-copied
 */
public record RiderProfile(
        double massKg,
        double cdAM2,
        double crr,
        double efficiency,
        AirDensityRule airDensity,
        double resistanceFactor,
        double maxPowerW,
        double thresholdPowerW,
        double hrOffsetBpm,
        Map<String, String> sources,
        Calibration calibration,
        JsonNode heartRateModel) {

    /** The {@code format} value of a profile file. */
    public static final String FORMAT = "gpx2web-rider-profile";

    /** The {@code version} written and read by this class. */
    public static final int FORMAT_VERSION = 1;

    /** The largest drag area accepted, m² (an upright tandem). */
    public static final double MAX_CDA_M2 = 1.5;

    /** The largest rolling resistance accepted (times {@link #MAX_FACTOR}, {@link Bike#MAX_CRR}). */
    public static final double MAX_CRR = 0.02;

    /** The smallest resistance factor. */
    public static final double MIN_FACTOR = 0.25;

    /** The largest resistance factor. */
    public static final double MAX_FACTOR = 2.5;

    /** The largest heart-rate offset, bpm. */
    public static final double MAX_HR_OFFSET_BPM = 60;

    /** The provenance of a value nobody set. */
    public static final String DEFAULT_SOURCE = "default";

    /** JSON field names, in file order (the keys of {@link #sources()}). */
    public static final List<String> FIELDS = List.of(
            "massKg",
            "cdAM2",
            "crr",
            "efficiency",
            "airDensity",
            "resistanceFactor",
            "maxPowerW",
            "thresholdPowerW",
            "hrOffsetBpm");

    /**
     * What a calibration measured.
     *
     * @param method {@code "timematch"} or {@code "ve"}, not {@code null}
     * @param ride the ride it was calibrated on (a file name), not {@code null}
     * @param figures quality figures by name (units in the names, e.g. {@code realMovingTimeS},
     *     {@code errorPct}, {@code veRmseM}), copied, insertion order kept
     * @param warnings what makes the calibration doubtful, copied
     */
    public record Calibration(String method, String ride, Map<String, Double> figures, List<String> warnings) {

        /**
         * {@code null} figures or warnings count as none.
         *
         * @throws NullPointerException when the method or the ride is {@code null}
         * @throws IllegalArgumentException when a figure is not finite
         */
        public Calibration {
            Objects.requireNonNull(method, "method");
            Objects.requireNonNull(ride, "ride");
            LinkedHashMap<String, Double> f = new LinkedHashMap<>();
            if (figures != null) {
                for (Map.Entry<String, Double> e : figures.entrySet()) {
                    Double v = e.getValue();
                    Checks.check(v != null && Double.isFinite(v), "calibration figure " + e.getKey(), "finite", v);
                    f.put(e.getKey(), v);
                }
            }
            figures = java.util.Collections.unmodifiableMap(f);
            warnings = warnings == null ? List.of() : List.copyOf(warnings);
        }
    }

    /**
     * Validates every value.
     *
     * @throws IllegalArgumentException naming the value when one is out of range, or a source names
     *     an unknown field
     * @throws NullPointerException when {@code airDensity} or {@code sources} is {@code null}
     */
    public RiderProfile {
        Checks.inRange("rider massKg", massKg, Cyclist.MIN_MASS_KG, Cyclist.MAX_MASS_KG);
        Checks.check(cdAM2 > 0 && cdAM2 <= MAX_CDA_M2, "rider cdAM2", "in (0, " + MAX_CDA_M2 + "]", cdAM2);
        Checks.inRange("rider crr", crr, 0, MAX_CRR);
        Checks.inRange("rider efficiency", efficiency, Bike.MIN_EFFICIENCY, 1);
        Objects.requireNonNull(airDensity, "airDensity");
        Checks.inRange("rider resistanceFactor", resistanceFactor, MIN_FACTOR, MAX_FACTOR);
        optionalPower("rider maxPowerW", maxPowerW);
        optionalPower("rider thresholdPowerW", thresholdPowerW);
        Checks.inRange("rider hrOffsetBpm", hrOffsetBpm, -MAX_HR_OFFSET_BPM, MAX_HR_OFFSET_BPM);
        LinkedHashMap<String, String> s = new LinkedHashMap<>();
        for (String f : FIELDS) {
            String v = sources.get(f);
            if (v != null) {
                s.put(f, v);
            }
        }
        for (String k : sources.keySet()) {
            Checks.check(FIELDS.contains(k), "rider sources", "one of " + FIELDS, k);
        }
        sources = java.util.Collections.unmodifiableMap(s);
        heartRateModel = heartRateModel == null || heartRateModel.isNull() ? null : heartRateModel.deepCopy();
    }

    private static void optionalPower(String name, double w) {
        Checks.check(Double.isNaN(w) || (w > 0 && w <= Cyclist.MAX_POWER_W), name, "NaN or in (0, 2500]", w);
    }

    /**
     * The default rider: the specification's 80 kg, Cd·A 0.7 × 0.5 m², Crr 0.004, efficiency 0.976;
     * air density from the file (1.225 kg/m³ without temperature), factor 1, no offset, powers
     * unknown.
     *
     * @return the default profile, every source {@value #DEFAULT_SOURCE}
     */
    public static RiderProfile defaults() {
        return new RiderProfile(
                Constants.DEFAULT_CYCLIST_MASS_KG,
                Constants.DEFAULT_DRAG_COEFFICIENT * Constants.DEFAULT_FRONTAL_AREA,
                Constants.DEFAULT_CRR,
                Constants.DEFAULT_DRIVETRAIN_EFFICIENCY,
                AirDensityRule.fromFile(),
                1.0,
                Double.NaN,
                Double.NaN,
                0.0,
                Map.of(),
                null,
                null);
    }

    /**
     * @param field a JSON field name of {@link #FIELDS}
     * @return where its value came from, {@value #DEFAULT_SOURCE} when nobody said
     */
    public String source(String field) {
        return sources.getOrDefault(field, DEFAULT_SOURCE);
    }

    private RiderProfile with(
            String field,
            String source,
            double massKg,
            double cdAM2,
            double crr,
            double efficiency,
            AirDensityRule airDensity,
            double resistanceFactor,
            double maxPowerW,
            double thresholdPowerW,
            double hrOffsetBpm) {
        Map<String, String> s = new LinkedHashMap<>(sources);
        s.put(field, Objects.requireNonNull(source, "source"));
        return new RiderProfile(
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm,
                s,
                calibration,
                heartRateModel);
    }

    /** @param v total mass, kg @param source where it came from @return a copy with that value */
    public RiderProfile withMassKg(double v, String source) {
        return with(
                "massKg",
                source,
                v,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v drag area, m² @param source where it came from @return a copy with that value */
    public RiderProfile withCdAM2(double v, String source) {
        return with(
                "cdAM2",
                source,
                massKg,
                v,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v rolling resistance @param source where it came from @return a copy with that value */
    public RiderProfile withCrr(double v, String source) {
        return with(
                "crr",
                source,
                massKg,
                cdAM2,
                v,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v drivetrain efficiency @param source where it came from @return a copy with that value */
    public RiderProfile withEfficiency(double v, String source) {
        return with(
                "efficiency",
                source,
                massKg,
                cdAM2,
                crr,
                v,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v the air-density rule @param source where it came from @return a copy with that rule */
    public RiderProfile withAirDensity(AirDensityRule v, String source) {
        return with(
                "airDensity",
                source,
                massKg,
                cdAM2,
                crr,
                efficiency,
                v,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v the resistance factor @param source where it came from @return a copy with that value */
    public RiderProfile withResistanceFactor(double v, String source) {
        return with(
                "resistanceFactor",
                source,
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                v,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v max power, W (NaN: unknown) @param source where it came from @return a copy */
    public RiderProfile withMaxPowerW(double v, String source) {
        return with(
                "maxPowerW",
                source,
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                v,
                thresholdPowerW,
                hrOffsetBpm);
    }

    /** @param v threshold power, W (NaN: unknown) @param source where it came from @return a copy */
    public RiderProfile withThresholdPowerW(double v, String source) {
        return with(
                "thresholdPowerW",
                source,
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                v,
                hrOffsetBpm);
    }

    /** @param v heart-rate offset, bpm @param source where it came from @return a copy */
    public RiderProfile withHrOffsetBpm(double v, String source) {
        return with(
                "hrOffsetBpm",
                source,
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                v);
    }

    /** @param c the calibration's figures, {@code null} for none @return a copy with them */
    public RiderProfile withCalibration(Calibration c) {
        return new RiderProfile(
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm,
                sources,
                c,
                heartRateModel);
    }

    /**
     * @param model the personal heart-rate model's JSON (owned by the {@code hr} module), {@code null}
     *     for none
     * @return a copy with it
     */
    public RiderProfile withHeartRateModel(JsonNode model) {
        return new RiderProfile(
                massKg,
                cdAM2,
                crr,
                efficiency,
                airDensity,
                resistanceFactor,
                maxPowerW,
                thresholdPowerW,
                hrOffsetBpm,
                sources,
                calibration,
                model);
    }

    /** @return Crr times the resistance factor: what the ride uses */
    public double effectiveCrr() {
        return crr * resistanceFactor;
    }

    /** @return Cd·A times the resistance factor, m²: what the ride uses */
    public double effectiveCdAM2() {
        return cdAM2 * resistanceFactor;
    }

    // ---- JSON -----------------------------------------------------------------------------------

    private static final ObjectMapper MAPPER = new ObjectMapper()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .configure(JsonGenerator.Feature.AUTO_CLOSE_TARGET, false)
            .configure(JsonParser.Feature.AUTO_CLOSE_SOURCE, false);

    /**
     * @param file a profile file
     * @return the profile
     * @throws java.nio.file.NoSuchFileException when the file does not exist
     * @throws RiderProfileFormatException when it is not a valid profile (message with the file and,
     *     for JSON errors, line and column)
     * @throws IOException on other read errors
     */
    public static RiderProfile read(Path file) throws IOException {
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, file.toString());
        }
    }

    /**
     * Reads a profile. A numeric field left out takes its {@link #defaults() default}; an unknown
     * field, another {@code format} or {@code version} is refused.
     *
     * @param in the JSON (not closed)
     * @param sourceName how to name the source in messages
     * @return the profile
     * @throws RiderProfileFormatException when it is not a valid profile
     * @throws IOException on read errors
     */
    public static RiderProfile read(InputStream in, String sourceName) throws IOException {
        ProfileFile f;
        try {
            f = MAPPER.readValue(in, ProfileFile.class);
        } catch (JsonProcessingException e) {
            JsonLocation loc = e.getLocation();
            String where = loc == null ? "" : " at line " + loc.getLineNr() + ", column " + loc.getColumnNr();
            throw new RiderProfileFormatException(
                    sourceName, "not a valid rider profile" + where + ": " + e.getOriginalMessage(), e);
        }
        if (f == null) {
            throw new RiderProfileFormatException(sourceName, "empty rider profile", null);
        }
        return f.toProfile(sourceName);
    }

    /**
     * @param json a profile as JSON text
     * @param sourceName how to name it in messages
     * @return the profile
     * @throws RiderProfileFormatException when it is not a valid profile
     */
    public static RiderProfile fromJson(String json, String sourceName) throws RiderProfileFormatException {
        try {
            return read(new java.io.ByteArrayInputStream(json.getBytes(StandardCharsets.UTF_8)), sourceName);
        } catch (RiderProfileFormatException e) {
            throw e;
        } catch (IOException e) {
            throw new RiderProfileFormatException(sourceName, e.getMessage(), e);
        }
    }

    /**
     * Writes the profile as JSON, atomically (a temporary file beside it, then a move).
     *
     * @param file the destination
     * @throws IOException on write errors
     */
    public void write(Path file) throws IOException {
        AtomicFiles.write(file, this::write);
    }

    /**
     * @param out where the JSON goes (not closed)
     * @throws IOException on write errors
     */
    public void write(OutputStream out) throws IOException {
        MAPPER.writeValue(out, ProfileFile.of(this));
        out.write('\n');
    }

    /** @return the profile as pretty-printed JSON, ending with a newline */
    public String toJson() {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        try {
            write(out);
        } catch (IOException e) {
            throw new IllegalStateException(e);
        }
        return out.toString(StandardCharsets.UTF_8);
    }

    /** The air-density rule in the file. */
    record AirDensityJson(String rule, Double kgM3) {}

    @JsonPropertyOrder({
        "format",
        "version",
        "massKg",
        "cdAM2",
        "crr",
        "efficiency",
        "airDensity",
        "resistanceFactor",
        "maxPowerW",
        "thresholdPowerW",
        "hrOffsetBpm",
        "sources",
        "calibration",
        "heartRateModel"
    })
    @JsonInclude(JsonInclude.Include.NON_NULL)
    record ProfileFile(
            String format,
            Integer version,
            Double massKg,
            Double cdAM2,
            Double crr,
            Double efficiency,
            AirDensityJson airDensity,
            Double resistanceFactor,
            Double maxPowerW,
            Double thresholdPowerW,
            Double hrOffsetBpm,
            Map<String, String> sources,
            Calibration calibration,
            JsonNode heartRateModel) {

        static ProfileFile of(RiderProfile p) {
            return new ProfileFile(
                    FORMAT,
                    FORMAT_VERSION,
                    p.massKg,
                    p.cdAM2,
                    p.crr,
                    p.efficiency,
                    new AirDensityJson(p.airDensity.mode().jsonName(), p.airDensity.kgM3()),
                    p.resistanceFactor,
                    nullIfNaN(p.maxPowerW),
                    nullIfNaN(p.thresholdPowerW),
                    p.hrOffsetBpm,
                    p.sources,
                    p.calibration,
                    p.heartRateModel);
        }

        RiderProfile toProfile(String source) throws RiderProfileFormatException {
            if (!FORMAT.equals(format)) {
                throw new RiderProfileFormatException(
                        source,
                        "\"format\" must be \"" + FORMAT + "\", got "
                                + (format == null ? "nothing" : "\"" + format + "\""),
                        null);
            }
            if (version == null || version != FORMAT_VERSION) {
                throw new RiderProfileFormatException(
                        source,
                        "unsupported \"version\" " + version + " (this library reads " + FORMAT_VERSION + ")",
                        null);
            }
            RiderProfile d = defaults();
            AirDensityRule rule = d.airDensity;
            if (airDensity != null) {
                AirDensityRule.Mode mode = null;
                for (AirDensityRule.Mode m : AirDensityRule.Mode.values()) {
                    if (m.jsonName().equals(airDensity.rule())) {
                        mode = m;
                    }
                }
                if (mode == null) {
                    throw new RiderProfileFormatException(
                            source,
                            "\"airDensity.rule\" must be \"fixed\" or \"file\", got " + airDensity.rule(),
                            null);
                }
                if (mode == AirDensityRule.Mode.FIXED && airDensity.kgM3() == null) {
                    throw new RiderProfileFormatException(source, "a fixed \"airDensity\" needs \"kgM3\"", null);
                }
                double kg = airDensity.kgM3() == null ? Constants.DEFAULT_AIR_DENSITY : airDensity.kgM3();
                try {
                    rule = new AirDensityRule(mode, kg);
                } catch (IllegalArgumentException e) {
                    throw new RiderProfileFormatException(source, e.getMessage(), e);
                }
            }
            Map<String, String> s = sources == null ? Map.of() : sources;
            if (s.values().stream().anyMatch(Objects::isNull)) {
                throw new RiderProfileFormatException(source, "a \"sources\" value is null", null);
            }
            try {
                return new RiderProfile(
                        or(massKg, d.massKg),
                        or(cdAM2, d.cdAM2),
                        or(crr, d.crr),
                        or(efficiency, d.efficiency),
                        rule,
                        or(resistanceFactor, d.resistanceFactor),
                        or(maxPowerW, Double.NaN),
                        or(thresholdPowerW, Double.NaN),
                        or(hrOffsetBpm, d.hrOffsetBpm),
                        s,
                        calibration,
                        heartRateModel);
            } catch (IllegalArgumentException | NullPointerException e) {
                throw new RiderProfileFormatException(source, e.getMessage(), e);
            }
        }

        private static double or(Double v, double d) {
            return v == null ? d : v;
        }

        private static Double nullIfNaN(double v) {
            return Double.isNaN(v) ? null : v;
        }
    }

    /** @return one line per value with its source, for the command line */
    public List<String> describe() {
        List<String> lines = new ArrayList<>();
        lines.add(line("massKg", fmt(massKg) + " kg"));
        lines.add(line("cdAM2", fmt(cdAM2) + " m²"));
        lines.add(line("crr", fmt(crr)));
        lines.add(line("efficiency", fmt(efficiency)));
        lines.add(line(
                "airDensity",
                airDensity.mode() == AirDensityRule.Mode.FIXED
                        ? fmt(airDensity.kgM3()) + " kg/m³"
                        : "from temperature and elevation (" + fmt(airDensity.kgM3()) + " kg/m³ without)"));
        lines.add(line("resistanceFactor", fmt(resistanceFactor)));
        lines.add(line("maxPowerW", Double.isNaN(maxPowerW) ? "unknown" : fmt(maxPowerW) + " W"));
        lines.add(line("thresholdPowerW", Double.isNaN(thresholdPowerW) ? "unknown" : fmt(thresholdPowerW) + " W"));
        lines.add(line("hrOffsetBpm", fmt(hrOffsetBpm) + " bpm"));
        return lines;
    }

    private String line(String field, String value) {
        return field + " " + value + " (" + source(field) + ")";
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.4g", v);
    }
}
