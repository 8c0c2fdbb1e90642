<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>io.github.glandais.gpx2web</groupId>
    <artifactId>gpx2web-parent</artifactId>
    <version>1.0.0-SNAPSHOT</version>
  </parent>

  <!-- JMH benchmarks, against the peers a user would pick instead (jpx for GPX, JTS for
       Douglas-Peucker). Built only with -Pbench:
         mvn -q -Pbench -pl bench -am package -DskipTests
         java -jar bench/target/benchmarks.jar -rf json -rff bench/results.json
       The peers are benchmark-only dependencies: no library jar depends on them. Never deployed. -->
  <artifactId>bench</artifactId>
  <name>gpx2web bench</name>

  <properties>
    <module.name>io.github.glandais.gpx2web.bench</module.name>
    <!-- peers, versions kept here only (not in the parent: no library module may use them) -->
    <jpx.version>3.2.1</jpx.version>
    <jts.version>1.20.0</jts.version>
    <jol.version>0.17</jol.version>
    <woodstox.version>7.3.0</woodstox.version>
    <maven.deploy.skip>true</maven.deploy.skip>
    <maven.install.skip>true</maven.install.skip>
  </properties>

  <dependencies>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>gpx</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>virtual</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>hr</artifactId></dependency>
    <!-- Smile's fits may need BLAS/LAPACK: the natives are optional in hr -->
    <dependency><groupId>org.bytedeco</groupId><artifactId>openblas</artifactId><version>${openblas.version}</version></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>openblas</artifactId><version>${openblas.version}</version><classifier>${natives.classifier}</classifier></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>javacpp</artifactId><version>${javacpp.version}</version></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>javacpp</artifactId><version>${javacpp.version}</version><classifier>${natives.classifier}</classifier></dependency>
    <!-- the random-forest experiment (RandomForestComparison) -->
    <dependency><groupId>com.github.haifengl</groupId><artifactId>smile-core</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>maps</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId></dependency>
    <dependency><groupId>org.openjdk.jmh</groupId><artifactId>jmh-core</artifactId></dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <scope>provided</scope>
    </dependency>
    <dependency><groupId>io.jenetics</groupId><artifactId>jpx</artifactId><version>${jpx.version}</version></dependency>
    <dependency><groupId>org.locationtech.jts</groupId><artifactId>jts-core</artifactId><version>${jts.version}</version></dependency>
    <!-- bare StAX scans of the other parsers (GpxReadBenchmark.staxScanAalto/staxScanWoodstox) -->
    <dependency><groupId>com.fasterxml</groupId><artifactId>aalto-xml</artifactId></dependency>
    <dependency><groupId>com.fasterxml.woodstox</groupId><artifactId>woodstox-core</artifactId><version>${woodstox.version}</version></dependency>
    <dependency><groupId>org.openjdk.jol</groupId><artifactId>jol-core</artifactId><version>${jol.version}</version></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <annotationProcessorPaths>
            <path>
              <groupId>org.openjdk.jmh</groupId>
              <artifactId>jmh-generator-annprocess</artifactId>
              <version>${jmh.version}</version>
            </path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
      <plugin>
        <!-- one runnable jar: bench/target/benchmarks.jar -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>benchmarks</finalName>
              <outputFile>${project.build.directory}/benchmarks.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.github.glandais.gpx.bench.BenchMain</mainClass>
                  <manifestEntries>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
