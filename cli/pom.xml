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

  <artifactId>cli</artifactId>
  <name>gpx2web cli</name>

  <properties>
    <module.name>io.github.glandais.gpx2web.cli</module.name>
  </properties>

  <dependencies>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>gpx</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>gpx</artifactId><type>test-jar</type><scope>test</scope></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>hr</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>virtual</artifactId></dependency>
    <dependency><groupId>io.github.glandais.gpx2web</groupId><artifactId>maps</artifactId></dependency>
    <!-- hr declares the OpenBLAS natives optional (prediction needs none); the command line trains
         (hr train), so it bundles them for linux-x86_64 -->
    <dependency><groupId>org.bytedeco</groupId><artifactId>openblas</artifactId><version>${openblas.version}</version></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>openblas</artifactId><version>${openblas.version}</version><classifier>${natives.classifier}</classifier></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>javacpp</artifactId><version>${javacpp.version}</version></dependency>
    <dependency><groupId>org.bytedeco</groupId><artifactId>javacpp</artifactId><version>${javacpp.version}</version><classifier>${natives.classifier}</classifier></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
    <dependency><groupId>com.fasterxml.jackson.core</groupId><artifactId>jackson-databind</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-nop</artifactId></dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- one runnable jar: cli/target/gpx2web.jar -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <finalName>gpx2web</finalName>
              <outputFile>${project.build.directory}/gpx2web.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>io.github.glandais.gpx.cli.Gpx2Web</mainClass>
                  <manifestEntries>
                    <Automatic-Module-Name>${module.name}</Automatic-Module-Name>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <!-- the readers create Aalto's factory by its class name; without its StAX service
                       registration, XMLInputFactory.newFactory() in this jar stays the JDK's -->
                  <artifact>com.fasterxml:aalto-xml</artifact>
                  <excludes>
                    <exclude>META-INF/services/javax.xml.stream.*</exclude>
                  </excludes>
                </filter>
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
