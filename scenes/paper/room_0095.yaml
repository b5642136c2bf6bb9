format: pipetool/scene-1
name: room_0095
cell: 0.1
room: [6.0, 10.0, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.8]
- kind: column
  min: [0.0, 9.3, 0.0]
  max: [0.7, 10.0, 3.8]
- kind: column
  min: [0.0, 4.2, 0.0]
  max: [0.7, 4.9, 3.8]
- kind: column
  min: [5.3, 0.0, 0.0]
  max: [6.0, 0.7, 3.8]
- kind: column
  min: [5.3, 9.3, 0.0]
  max: [6.0, 10.0, 3.8]
- kind: column
  min: [5.3, 4.2, 0.0]
  max: [6.0, 4.9, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [6.0, 0.4, 3.8]
  role: main
- kind: beam
  min: [0.0, 9.6, 3.2]
  max: [6.0, 10.0, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 10.0, 3.8]
  role: main
- kind: beam
  min: [5.6, 0.0, 3.2]
  max: [6.0, 10.0, 3.8]
  role: main
- kind: beam
  min: [0.0, 4.3, 3.2]
  max: [6.0, 4.7, 3.8]
  role: main
- kind: beam
  min: [0.0, 3.5, 3.5]
  max: [6.0, 3.8, 3.8]
  role: secondary
- kind: beam
  min: [0.0, 6.0, 3.5]
  max: [6.0, 6.3, 3.8]
  role: secondary
- kind: beam
  min: [0.0, 8.9, 3.5]
  max: [6.0, 9.2, 3.8]
  role: secondary
pipes:
- id: p1
  start: [6.0, 7.95, 0.75]
  end: [0.0, 2.05, 1.95]
  diameter: 0.1
