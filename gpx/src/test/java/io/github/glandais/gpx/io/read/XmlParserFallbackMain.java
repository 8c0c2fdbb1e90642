package io.github.glandais.gpx.io.read;

import java.nio.charset.StandardCharsets;
import java.util.Base64;

/**
 * Run by {@link XmlParserFallbackTest} in a child JVM whose class path lacks Aalto and the Stax2
 * API (an embedder who excluded them): prints the parser the reader picked, then, for each
 * Base64-encoded document of its standard input (one a line), the outcome of a strict and a lenient
 * read (fast path off) on one line each, Base64-encoded.
 */
public final class XmlParserFallbackMain {

    private XmlParserFallbackMain() {}

    /**
     * @param args none
     * @throws java.io.IOException if the standard input fails
     */
    public static void main(String[] args) throws java.io.IOException {
        System.out.println(XmlParsers.kind());
        java.io.BufferedReader in =
                new java.io.BufferedReader(new java.io.InputStreamReader(System.in, StandardCharsets.US_ASCII));
        for (String arg = in.readLine(); arg != null && !arg.isEmpty(); arg = in.readLine()) {
            byte[] doc = Base64.getDecoder().decode(arg);
            for (GPXFileReader r : new GPXFileReader[] {new GPXFileReader(), GPXFileReader.lenient()}) {
                String outcome = FastPathDifferential.outcome(r.withFastPath(false), doc);
                System.out.println(Base64.getEncoder().encodeToString(outcome.getBytes(StandardCharsets.UTF_8)));
            }
        }
    }
}
