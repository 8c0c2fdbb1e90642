package io.github.glandais.gpx.io.fit;

import com.garmin.fit.Decode;
import com.garmin.fit.DeveloperField;
import com.garmin.fit.Field;
import com.garmin.fit.Mesg;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.function.Predicate;

/**
 * A field-level comparison of two FIT files, as the Garmin SDK decodes them: message counts per
 * type, then, message by message of each type, every field and developer field whose values differ.
 *
 * <p>Messages of a type are paired in file order; when a type's counts differ and its messages are
 * timed, they are paired by timestamp instead, so that a dropped record shows as one message "only in
 * A" rather than as every later record being different. Expanded fields (computed by the decoder
 * from components) are compared as decoded. Headers, CRCs and message definitions are not compared.
 *
 * <pre>{@code
 * FitDiff.Result d = FitDiff.compare(Path.of("a.fit"), Path.of("b.fit"));
 * if (!d.equal()) d.lines(50).forEach(System.out::println);
 * }</pre>
 */
public final class FitDiff {

    private FitDiff() {}

    /**
     * One difference.
     *
     * @param message the message name, e.g. {@code "session"}
     * @param index the message's index among the messages of its type in A ({@code -1} when only in
     *     B)
     * @param field the field name ({@code "dev 0:3 name"} for a developer field), or {@code null} for
     *     a message present on one side only
     * @param a the value in A ({@code "absent"} when missing)
     * @param b the value in B
     */
    public record Difference(String message, int index, String field, String a, String b) {

        /** Checks the names. */
        public Difference {
            Objects.requireNonNull(message, "message");
            Objects.requireNonNull(a, "a");
            Objects.requireNonNull(b, "b");
        }

        /** @return {@code message.field} ({@code message} alone for a message on one side only) */
        public String key() {
            return field == null ? message : message + "." + field;
        }

        @Override
        public String toString() {
            String where = message + " #" + index;
            return field == null ? where + ": " + a + " | " + b : where + " " + field + ": " + a + " | " + b;
        }
    }

    /**
     * What {@link #compare} found.
     *
     * @param countsA message name → count in A, in order of first appearance
     * @param countsB message name → count in B
     * @param differences the field differences, in file order of A
     */
    public record Result(Map<String, Integer> countsA, Map<String, Integer> countsB, List<Difference> differences) {

        /** Copies. */
        public Result {
            countsA = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(countsA));
            countsB = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(countsB));
            differences = List.copyOf(differences);
        }

        /** @return whether both files hold the same messages with the same values */
        public boolean equal() {
            return countsA.equals(countsB) && differences.isEmpty();
        }

        /**
         * @param declared the differences an operation declares (e.g. {@code d ->
         *     d.key().equals("record.altitude")})
         * @return this result without them (counts unchanged)
         */
        public Result except(Predicate<Difference> declared) {
            return new Result(
                    countsA,
                    countsB,
                    differences.stream().filter(declared.negate()).toList());
        }

        /**
         * @param maxDifferences how many difference lines to print at most, {@code >= 0}
         * @return the printable report: one line per message type whose counts differ (or "same N
         *     messages"), then the differences, then how many more were left out
         */
        public List<String> lines(int maxDifferences) {
            if (maxDifferences < 0) {
                throw new IllegalArgumentException("maxDifferences must be >= 0, got " + maxDifferences);
            }
            List<String> out = new ArrayList<>();
            Map<String, Integer> all = new LinkedHashMap<>(countsA);
            countsB.forEach(all::putIfAbsent);
            int same = 0;
            for (String name : all.keySet()) {
                int a = countsA.getOrDefault(name, 0);
                int b = countsB.getOrDefault(name, 0);
                if (a != b) {
                    out.add("count " + name + ": " + a + " | " + b);
                } else {
                    same += a;
                }
            }
            out.add(0, "messages: " + sum(countsA) + " | " + sum(countsB) + " (" + same + " in types of equal count)");
            Map<String, Integer> perKey = new TreeMap<>();
            for (Difference d : differences) {
                perKey.merge(d.key(), 1, Integer::sum);
            }
            perKey.forEach((k, n) -> out.add("differs: " + k + " in " + n + " message" + (n == 1 ? "" : "s")));
            int shown = Math.min(maxDifferences, differences.size());
            for (int i = 0; i < shown; i++) {
                out.add(differences.get(i).toString());
            }
            if (differences.size() > shown) {
                out.add("... and " + (differences.size() - shown) + " more differences");
            }
            if (equal()) {
                out.add("no difference");
            }
            return out;
        }

        private static int sum(Map<String, Integer> m) {
            int n = 0;
            for (int v : m.values()) {
                n += v;
            }
            return n;
        }
    }

    /**
     * @param a a FIT file
     * @param b another
     * @return what differs
     * @throws FitFormatException when either is not a readable FIT file
     * @throws IOException when either cannot be read
     */
    public static Result compare(Path a, Path b) throws IOException {
        return compare(decode(a), decode(b));
    }

    /**
     * @param a the bytes of a FIT file
     * @param b another
     * @return what differs
     * @throws FitFormatException when either is not readable FIT
     */
    public static Result compare(byte[] a, byte[] b) throws FitFormatException {
        return compare(decode(a, "A"), decode(b, "B"));
    }

    /**
     * Decodes a FIT file with the SDK: every message in file order, over its chained files.
     *
     * @param file the file
     * @return its messages (the decoder's own objects)
     * @throws FitFormatException when the file is not readable FIT
     * @throws IOException when it cannot be read
     */
    static List<Mesg> decode(Path file) throws IOException {
        byte[] data;
        try (InputStream in = Files.newInputStream(file)) {
            data = in.readAllBytes();
        }
        return decode(data, file.toString());
    }

    private static List<Mesg> decode(byte[] data, String source) throws FitFormatException {
        List<Mesg> out = new ArrayList<>();
        for (FitContainer.Part part : FitContainer.split(data, source, false, new ArrayList<>())) {
            Decode decode = new Decode();
            try {
                decode.read(new ByteArrayInputStream(data, part.offset(), part.end() - part.offset()), out::add);
            } catch (RuntimeException e) {
                throw new FitFormatException(
                        source, "cannot decode FIT data: " + e.getMessage(), part.offset(), -1, -1, e);
            }
        }
        return out;
    }

    private static Result compare(List<Mesg> a, List<Mesg> b) {
        Map<Integer, List<Mesg>> byTypeA = byType(a);
        Map<Integer, List<Mesg>> byTypeB = byType(b);
        List<Difference> diffs = new ArrayList<>();
        List<Integer> types = new ArrayList<>(byTypeA.keySet());
        for (Integer t : byTypeB.keySet()) {
            if (!byTypeA.containsKey(t)) {
                types.add(t);
            }
        }
        for (int type : types) {
            compareType(byTypeA.getOrDefault(type, List.of()), byTypeB.getOrDefault(type, List.of()), diffs);
        }
        return new Result(counts(a), counts(b), diffs);
    }

    private static void compareType(List<Mesg> a, List<Mesg> b, List<Difference> out) {
        String name = FitDocument.name(a.isEmpty() ? b.get(0) : a.get(0));
        if (a.size() != b.size() && timed(a) && timed(b)) {
            int i = 0;
            int j = 0;
            while (i < a.size() || j < b.size()) {
                long ta = i < a.size() ? time(a.get(i)) : Long.MAX_VALUE;
                long tb = j < b.size() ? time(b.get(j)) : Long.MAX_VALUE;
                if (ta == tb) {
                    compareMesg(name, i, a.get(i), b.get(j), out);
                    i++;
                    j++;
                } else if (ta < tb) {
                    out.add(new Difference(name, i, null, "at " + ta, "absent"));
                    i++;
                } else {
                    out.add(new Difference(name, -1, null, "absent", "at " + tb));
                    j++;
                }
            }
            return;
        }
        int n = Math.min(a.size(), b.size());
        for (int i = 0; i < n; i++) {
            compareMesg(name, i, a.get(i), b.get(i), out);
        }
        for (int i = n; i < a.size(); i++) {
            out.add(new Difference(name, i, null, "present", "absent"));
        }
        for (int i = n; i < b.size(); i++) {
            out.add(new Difference(name, -1, null, "absent", "present"));
        }
    }

    private static void compareMesg(String name, int index, Mesg a, Mesg b, List<Difference> out) {
        Map<Integer, Field> fa = fields(a);
        Map<Integer, Field> fb = fields(b);
        for (Map.Entry<Integer, Field> e : fa.entrySet()) {
            Field other = fb.get(e.getKey());
            String va = values(e.getValue());
            String vb = other == null ? "absent" : values(other);
            if (!va.equals(vb)) {
                out.add(new Difference(name, index, fieldName(e.getValue()), va, vb));
            }
        }
        for (Map.Entry<Integer, Field> e : fb.entrySet()) {
            if (!fa.containsKey(e.getKey())) {
                out.add(new Difference(name, index, fieldName(e.getValue()), "absent", values(e.getValue())));
            }
        }
        Map<String, DeveloperField> da = devFields(a);
        Map<String, DeveloperField> db = devFields(b);
        for (Map.Entry<String, DeveloperField> e : da.entrySet()) {
            DeveloperField other = db.get(e.getKey());
            String va = values(e.getValue());
            String vb = other == null ? "absent" : values(other);
            if (!va.equals(vb)) {
                out.add(new Difference(name, index, e.getKey(), va, vb));
            }
        }
        for (Map.Entry<String, DeveloperField> e : db.entrySet()) {
            if (!da.containsKey(e.getKey())) {
                out.add(new Difference(name, index, e.getKey(), "absent", values(e.getValue())));
            }
        }
    }

    private static String fieldName(Field f) {
        String n = f.getName();
        return n == null || n.isEmpty() || "unknown".equals(n) ? "field_" + f.getNum() : n;
    }

    private static Map<Integer, Field> fields(Mesg m) {
        Map<Integer, Field> out = new TreeMap<>();
        for (Field f : m.getFields()) {
            if (f.getNumValues() == 0) {
                continue; // a field without a value is no field
            }
            out.put(f.getNum(), f);
        }
        return out;
    }

    private static Map<String, DeveloperField> devFields(Mesg m) {
        Map<String, DeveloperField> out = new TreeMap<>();
        for (DeveloperField f : m.getDeveloperFields()) {
            if (f.getNumValues() == 0) {
                continue;
            }
            String n = f.getName();
            out.put("dev " + f.getDeveloperDataIndex() + ":" + f.getNum() + (n == null ? "" : " " + n), f);
        }
        return out;
    }

    private static String values(com.garmin.fit.FieldBase f) {
        int n = f.getNumValues();
        if (n == 1) {
            return String.valueOf(f.getValue(0));
        }
        StringBuilder sb = new StringBuilder("[");
        for (int i = 0; i < n; i++) {
            if (i > 0) {
                sb.append(", ");
            }
            sb.append(f.getValue(i));
        }
        return sb.append(']').toString();
    }

    private static boolean timed(List<Mesg> ms) {
        for (Mesg m : ms) {
            if (time(m) == Long.MIN_VALUE) {
                return false;
            }
        }
        return !ms.isEmpty();
    }

    private static long time(Mesg m) {
        Long t = m.getFieldLongValue(253);
        return t == null ? Long.MIN_VALUE : t;
    }

    private static Map<Integer, List<Mesg>> byType(List<Mesg> ms) {
        Map<Integer, List<Mesg>> out = new LinkedHashMap<>();
        for (Mesg m : ms) {
            out.computeIfAbsent(m.getNum(), k -> new ArrayList<>()).add(m);
        }
        return out;
    }

    private static Map<String, Integer> counts(List<Mesg> ms) {
        Map<String, Integer> out = new LinkedHashMap<>();
        for (Mesg m : ms) {
            out.merge(FitDocument.name(m), 1, Integer::sum);
        }
        return out;
    }

    /**
     * @param ms decoded messages
     * @param mesgNum a global message number ({@link com.garmin.fit.MesgNum})
     * @return how many of them have that number
     */
    static int count(List<Mesg> ms, int mesgNum) {
        int n = 0;
        for (Mesg m : ms) {
            n += m.getNum() == mesgNum ? 1 : 0;
        }
        return n;
    }
}
