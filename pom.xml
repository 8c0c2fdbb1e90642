<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>io.github.glandais.gpx2web</groupId>
  <artifactId>gpx2web-parent</artifactId>
  <version>1.0.0-SNAPSHOT</version>
  <packaging>pom</packaging>

  <name>gpx2web</name>
  <description>GPX cycling tools: read/write GPX and FIT, elevation fix, climbs, simplification,
    static maps and a physics-based virtual ride with simulated heart rate.</description>
  <url>https://github.com/glandais/gpx2web</url>

  <licenses>
    <license>
      <name>Apache License, Version 2.0</name>
      <url>https://www.apache.org/licenses/LICENSE-2.0.txt</url>
      <distribution>repo</distribution>
    </license>
  </licenses>

  <modules>
    <module>gpx</module>
    <module>hr</module>
    <module>virtual</module>
    <module>maps</module>
    <module>cli</module>
    <!-- tests only: the README example run from the module path -->
    <module>module-test</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>

    <fit.version>21.212.0</fit.version>
    <imageio-webp.version>3.15.0</imageio-webp.version>
    <caffeine.version>3.2.3</caffeine.version>
    <jackson.version>2.22.4</jackson.version>
    <aalto.version>1.3.3</aalto.version>
    <smile.version>2.6.0</smile.version>
    <!-- the natives Smile needs to train (optional in hr, bundled in the cli for one platform) -->
    <openblas.version>0.3.10-1.5.4</openblas.version>
    <javacpp.version>1.5.4</javacpp.version>
    <natives.classifier>linux-x86_64</natives.classifier>
    <slf4j.version>2.0.17</slf4j.version>
    <picocli.version>4.7.7</picocli.version>
    <junit.version>5.14.2</junit.version>
    <jazzer.version>0.30.0</jazzer.version>
    <jmh.version>1.37</jmh.version>
    <!-- the test suite runs under a decimal-comma locale to prove Locale.ROOT formatting -->
    <test.locale.args>-Duser.language=fr -Duser.country=FR -Dfile.encoding=UTF-8</test.locale.args>
    <!-- an automatic module name per jar; each module sets its own -->
    <module.name>io.github.glandais.gpx2web</module.name>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>io.github.glandais.gpx2web</groupId>
        <artifactId>gpx</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>io.github.glandais.gpx2web</groupId>
        <artifactId>gpx</artifactId>
        <version>${project.version}</version>
        <type>test-jar</type>
        <scope>test</scope>
      </dependency>
      <dependency>
        <groupId>io.github.glandais.gpx2web</groupId>
        <artifactId>hr</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>io.github.glandais.gpx2web</groupId>
        <artifactId>virtual</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>io.github.glandais.gpx2web</groupId>
        <artifactId>maps</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>com.garmin</groupId>
        <artifactId>fit</artifactId>
        <version>${fit.version}</version>
      </dependency>
      <dependency>
        <groupId>com.twelvemonkeys.imageio</groupId>
        <artifactId>imageio-webp</artifactId>
        <version>${imageio-webp.version}</version>
      </dependency>
      <dependency>
        <groupId>com.github.ben-manes.caffeine</groupId>
        <artifactId>caffeine</artifactId>
        <version>${caffeine.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.core</groupId>
        <artifactId>jackson-databind</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>com.github.haifengl</groupId>
        <artifactId>smile-core</artifactId>
        <version>${smile.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml</groupId>
        <artifactId>aalto-xml</artifactId>
        <version>${aalto.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-api</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-simple</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-nop</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>info.picocli</groupId>
        <artifactId>picocli</artifactId>
        <version>${picocli.version}</version>
      </dependency>
      <dependency>
        <!-- coverage-guided fuzzing of the readers (docs/fuzzing.md) -->
        <groupId>com.code-intelligence</groupId>
        <artifactId>jazzer-junit</artifactId>
        <version>${jazzer.version}</version>
        <scope>test</scope>
      </dependency>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-core</artifactId>
        <version>${jmh.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-generator-annprocess</artifactId>
        <version>${jmh.version}</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>com.diffplug.spotless</groupId>
        <artifactId>spotless-maven-plugin</artifactId>
      </plugin>
    </plugins>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
          <configuration>
            <release>17</release>
            <!-- -requires-automatic: the FIT SDK, Smile and TwelveMonkeys have no module descriptor (the FIT
                 SDK not even an Automatic-Module-Name: its module is "fit", from the file name);
                 -module: gpx exports its util package to hr/virtual/maps, not yet built when gpx is -->
            <compilerArgs>
              <arg>-Xlint:all,-processing,-serial,-options,-requires-automatic,-module</arg>
            </compilerArgs>
            <failOnWarning>true</failOnWarning>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.2</version>
          <configuration>
            <argLine>${test.locale.args} -Xmx4g</argLine>
            <trimStackTrace>false</trimStackTrace>
            <!-- the library jars have a module-info, but their tests run on the class path: the gpx
                 test-jar (fixtures, tile server) shares packages with gpx, a split package on the module
                 path, and fuzzing agents expect a class path. module-test runs on the module path. -->
            <useModulePath>false</useModulePath>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
          <configuration>
            <archive>
              <manifestEntries>
                <Automatic-Module-Name>${module.name}</Automatic-Module-Name>
              </manifestEntries>
            </archive>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-source-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-javadoc-plugin</artifactId>
          <version>3.11.2</version>
          <configuration>
            <doclint>none</doclint>
            <quiet>true</quiet>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>3.6.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-deploy-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>3.4.0</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>exec-maven-plugin</artifactId>
          <version>3.5.0</version>
        </plugin>
        <plugin>
          <!-- formatting gate: mvn spotless:apply formats, the default build checks -->
          <groupId>com.diffplug.spotless</groupId>
          <artifactId>spotless-maven-plugin</artifactId>
          <version>2.44.5</version>
          <configuration>
            <java>
              <palantirJavaFormat>
                <version>2.63.0</version>
              </palantirJavaFormat>
              <removeUnusedImports/>
            </java>
          </configuration>
          <executions>
            <execution>
              <id>check-format</id>
              <phase>verify</phase>
              <goals><goal>check</goal></goals>
            </execution>
          </executions>
        </plugin>
      </plugins>
    </pluginManagement>
  </build>

  <profiles>
    <profile>
      <!-- sources and javadoc jars, for publishing: mvn -Prelease deploy -->
      <id>release</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-source-plugin</artifactId>
            <executions>
              <execution>
                <id>attach-sources</id>
                <goals><goal>jar-no-fork</goal></goals>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-javadoc-plugin</artifactId>
            <executions>
              <execution>
                <id>attach-javadocs</id>
                <goals><goal>jar</goal></goals>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <profile>
      <!-- the Apache Spark module (downloads Spark 4.3.0, about 295 MB of jars): mvn -Pspark verify; .ci/run turns it on -->
      <id>spark</id>
      <modules>
        <module>spark</module>
      </modules>
    </profile>
    <profile>
      <!-- JMH benchmarks: mvn -Pbench package -DskipTests, then java -jar bench/target/benchmarks.jar -->
      <id>bench</id>
      <modules>
        <module>bench</module>
      </modules>
    </profile>
  </profiles>

  <distributionManagement>
    <repository>
      <id>gpx2web</id>
      <name>gpx2web on Repsy</name>
      <url>https://repo.repsy.io/mvn/glandais/gpx2web</url>
    </repository>
    <snapshotRepository>
      <id>gpx2web</id>
      <name>gpx2web on Repsy</name>
      <url>https://repo.repsy.io/mvn/glandais/gpx2web</url>
    </snapshotRepository>
  </distributionManagement>
</project>
